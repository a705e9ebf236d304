//! `sagittal explain`: which single input angle would make a static posture's largest safe
//! load a target — for each of the six angles alone, the values within the ranges of motion
//! that give it (`sagittal_model::angle_search`), the posture checks there, and, where no
//! value gives it, the nearest the angle comes. A reading offered, never applied.

use std::io::Write;

use anyhow::Result;
use sagittal_model::angle_search::{crossings, fit_one_angle, with_angle, Target};
use sagittal_model::evaluate_static;
use sagittal_model::evaluation::resolve_posture;

use crate::args::inputs::{self, with_posture_hint};
use crate::args::ExplainArgs;
use crate::error::InputError;
use crate::finite::check_output;
use crate::render::explain::{AngleExplanation, Crossing, Explanation};
use crate::units::Units;
use sagittal_validation::cases;

pub(crate) fn run(args: &ExplainArgs, out: &mut dyn Write) -> Result<()> {
    let units: Units = args.output.units.into();
    let body = inputs::body(&args.body, &args.choices, units)?;
    let options = inputs::options(&args.choices, units, false)?;
    let load_choices = inputs::load_choices(&args.choices);
    let posture = inputs::posture(&args.posture)?;
    resolve_posture(&body, &posture, &options).map_err(with_posture_hint)?;
    let target = inputs::load(Some(&args.target), units)
        .map_err(|e| InputError::new("--target", e.value, e.expected))?;
    if target <= 0.0 {
        return Err(InputError::new("--target", args.target.trim(), "a load above 0").into());
    }
    let as_given = evaluate_static(&body, &posture, 0.0, &options)?;
    let goal = Target {
        body: &body,
        options,
        load: target,
    };
    let mut angles = Vec::new();
    for i in 0..6 {
        let found = crossings(&goal, &posture, i)
            .into_iter()
            .map(|value| -> Result<Crossing> {
                let p = with_angle(&posture, i, value);
                let e = evaluate_static(&body, &p, 0.0, &options)?;
                let link_angles = resolve_posture(&body, &p, &options)?;
                Ok(Crossing {
                    value,
                    checks: cases::checks(&body, &e, &link_angles, p.theta8, load_choices),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let nearest = if found.is_empty() {
            fit_one_angle(std::slice::from_ref(&goal), &posture, i).map(|f| (f.value, f.loads[0]))
        } else {
            None
        };
        angles.push(AngleExplanation {
            angle: i,
            value: posture.to_array()[i],
            crossings: found,
            nearest,
        });
    }
    let explanation = Explanation {
        posture,
        target,
        safe_load: {
            let s = as_given.safe_loads_by(options.safe_load_by).interval;
            (!s.is_empty() && s.hi.is_finite()).then_some(s.hi)
        },
        angles,
        choices: load_choices,
        options,
    };
    let document = explanation.to_json();
    check_output(&document)?;
    if args.output.json {
        serde_json::to_writer_pretty(&mut *out, &document)?;
        writeln!(out)?;
    } else {
        write!(out, "{}", explanation.to_text(units))?;
    }
    Ok(())
}

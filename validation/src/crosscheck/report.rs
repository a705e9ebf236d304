//! The human sides of `sagittal validate`'s report: the terminal summary, `report.md` (what a
//! reviewer reads first: pass or fail per section and channel, the worst cases as the command
//! lines that reproduce them, the paper's Table 3 beside the project's values) and the
//! self-contained `index.html` with inline SVG plots (plotters' SVG backend into a string).

use std::fmt::Write as _;

use anyhow::Result;
use plotters::prelude::*;

use crate::crosscheck::metrics::{Channel, CHANNELS};
use crate::crosscheck::suite::{PlotData, ValidationReport};

fn verdict(pass: bool) -> &'static str {
    if pass {
        "PASS"
    } else {
        "FAIL"
    }
}

/// The lines printed on the terminal.
pub fn summary(r: &ValidationReport) -> String {
    let mut s = String::new();
    for sec in &r.sections {
        let _ = writeln!(
            s,
            "{:<18} {:<10} {:>4} cases  max relative error {:.2e}  {} ({} over)",
            sec.name,
            sec.probe,
            sec.cases,
            sec.max_relative_error,
            verdict(sec.pass),
            sec.failures
        );
    }
    if let Some(faults) = &r.faults {
        for f in faults {
            let _ = writeln!(
                s,
                "fault {:<32} {} (error {:.2e}, tolerance {:.0e})",
                f.name,
                if f.detected { "caught" } else { "MISSED" },
                f.error,
                f.tolerance
            );
        }
    }
    let _ = writeln!(s, "overall: {}", verdict(r.pass));
    s
}

/// `report.md`.
pub fn markdown(r: &ValidationReport) -> String {
    let mut s = String::new();
    let m = &r.metadata;
    let _ = writeln!(s, "# sagittal validation report\n");
    let _ = writeln!(
        s,
        "**Overall: {}.** Seed {}, {} random static cases{}, sagittal {}, rapier2d {} ({}). \
         Wall time is in `timing.json` (kept out of `report.json`, which is byte-identical for \
         the same arguments).\n",
        verdict(r.pass),
        m.seed,
        m.cases,
        if m.thorough { " (thorough: ×5)" } else { "" },
        m.sagittal_version,
        m.rapier_version,
        m.precision
    );
    let _ = writeln!(s, "## Sections\n");
    let _ = writeln!(
        s,
        "| section | probe | dt (s) | iterations | cases | max relative error | result | tolerance |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
    for sec in &r.sections {
        let _ = writeln!(
            s,
            "| {} | {} | {:e} | {} | {} | {:.2e} | {} ({} over) | {} |",
            sec.name,
            sec.probe,
            sec.dt,
            sec.iterations,
            sec.cases,
            sec.max_relative_error,
            verdict(sec.pass),
            sec.failures,
            sec.tolerance_rule
        );
    }
    let _ = writeln!(s, "\n## Worst cases\n");
    for sec in &r.sections {
        if let Some(w) = &sec.worst_case {
            let _ = writeln!(
                s,
                "- **{}**: {} — relative error {:.2e} against {:.2e}. Reproduce with \
                 `sagittal {}` and `sagittal simulate --probe {} {}`.",
                sec.name,
                w.label,
                w.relative_error,
                w.tolerance,
                w.case.args,
                sec.probe,
                w.case.args.split_once(' ').map(|x| x.1).unwrap_or("")
            );
        }
    }
    let _ = writeln!(s, "\n## Channels\n");
    let _ = writeln!(
        s,
        "Per section and channel: max |error| (N or N·m) with the case and instant where it \
         occurs, RMS, NRMS (by the model's peak-to-peak), relative L2, and the largest \
         per-case relative error.\n"
    );
    for sec in &r.sections {
        let _ = writeln!(s, "### {}\n", sec.name);
        let _ = writeln!(
            s,
            "| channel | max abs error | at (case, t s) | RMS | NRMS | rel L2 | max rel |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|");
        for c in &sec.channels {
            let at = c
                .worst
                .map(|w| format!("{}, {:.3}", w.case, w.t))
                .unwrap_or_default();
            let opt = |v: Option<f64>| v.map(|x| format!("{x:.2e}")).unwrap_or("—".into());
            let _ = writeln!(
                s,
                "| {} | {:.2e} | {} | {:.2e} | {} | {} | {:.2e} |",
                c.channel,
                c.max_abs_error,
                at,
                c.rms,
                opt(c.nrms),
                opt(c.relative_l2),
                c.max_relative_error
            );
        }
        let _ = writeln!(s);
    }
    let _ = writeln!(s, "## Convergence of the constraint probe in dt\n");
    let _ = writeln!(
        s,
        "| case | relative error at dt = 1, 2, 4 ms | observed order | fitted order | \
         Richardson at dt → 0 | peak compression: observed order, extrapolated − model (N), GCI |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for c in &r.convergence {
        let e = &c.relative_error;
        let opt = |v: Option<f64>, p: usize| v.map(|x| format!("{x:.p$e}")).unwrap_or("—".into());
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {}, {}, {} |",
            c.case,
            e.engine
                .iter()
                .map(|v| format!("{v:.2e}"))
                .collect::<Vec<_>>()
                .join(", "),
            opt(e.observed_order, 2),
            opt(e.fitted_order, 2),
            opt(e.extrapolated, 2),
            opt(c.peak_compression.observed_order, 2),
            opt(c.peak_compression.extrapolated_discrepancy, 2),
            opt(c.peak_compression.gci, 1)
        );
    }
    if let Some(faults) = &r.faults {
        let _ = writeln!(s, "\n## Seeded faults against the inverse probe\n");
        let _ = writeln!(
            s,
            "| fault | detected | error | tolerance | shows most in |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|");
        for f in faults {
            let _ = writeln!(
                s,
                "| {} | {} | {:.2e} | {:.0e} | {} |",
                f.name,
                if f.detected { "yes" } else { "**no**" },
                f.error,
                f.tolerance,
                f.worst_case
            );
        }
    }
    let _ = writeln!(s, "\n## The paper's results\n");
    let _ = writeln!(s, "### Case study 2, Table 3 (static maximum loads)\n");
    let _ = writeln!(s, "```");
    s.push_str(&crate::paper::table3_text(&r.paper.table3));
    let _ = writeln!(s, "```\n");
    let _ = writeln!(s, "### Case study 1, Fig. 5\n");
    let _ = writeln!(s, "```");
    s.push_str(&crate::paper::fig5::text(&r.paper.case_study_1));
    let _ = writeln!(s, "```\n");
    let _ = writeln!(
        s,
        "The stoop of case study 1 is also checked against the engine in the \
         `inverse-motion` and `constraint-motion` sections above."
    );
    s
}

/// One SVG chart as a string.
fn svg(
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<SVGBackend, plotters::coord::Shift>) -> Result<()>,
) -> Result<String> {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, size).into_drawing_area();
        root.fill(&WHITE)
            .map_err(|e| anyhow::anyhow!("drawing: {e}"))?;
        draw(&root)?;
        root.present()
            .map_err(|e| anyhow::anyhow!("drawing: {e}"))?;
    }
    Ok(out)
}

const COLOURS: [RGBColor; 4] = [
    RGBColor(40, 90, 180),
    RGBColor(200, 60, 40),
    RGBColor(40, 150, 70),
    RGBColor(150, 80, 170),
];

fn err(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow::anyhow!("drawing: {e}")
}

/// log10 of a relative error, floored at 1e-17 for drawing.
fn lg(v: f64) -> f64 {
    v.max(1e-17).log10()
}

fn channel_plot(r: &ValidationReport) -> Result<String> {
    svg((900, 420), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(
                "largest relative error per channel (log10): Fx, Fy, M at each joint, then the compression",
                ("sans-serif", 16),
            )
            .margin(12)
            .x_label_area_size(60)
            .y_label_area_size(50)
            .build_cartesian_2d(-0.5..(CHANNELS as f64 - 0.5), -17.0..0.0)
            .map_err(err)?;
        // One label per joint, under its middle (Fy) point, and the compression's: 22 full
        // channel names do not fit.
        let names: Vec<String> = Channel::all()
            .iter()
            .enumerate()
            .map(|(i, c)| match i {
                i if i == CHANNELS - 1 => "compr.".to_string(),
                i if i % 3 == 1 => c.joint.name().to_string(),
                _ => String::new(),
            })
            .collect();
        chart
            .configure_mesh()
            .x_labels(CHANNELS)
            .x_label_formatter(&|x| {
                let i = x.round() as usize;
                names.get(i).cloned().unwrap_or_default()
            })
            .y_desc("log10 relative error")
            .draw()
            .map_err(err)?;
        for (k, sec) in r.sections.iter().enumerate() {
            let colour = COLOURS[k % COLOURS.len()];
            let points: Vec<(f64, f64)> = sec
                .channels
                .iter()
                .enumerate()
                .map(|(i, c)| (i as f64, lg(c.max_relative_error)))
                .collect();
            chart
                .draw_series(LineSeries::new(points.clone(), colour.stroke_width(1)))
                .map_err(err)?
                .label(sec.name)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour));
            chart
                .draw_series(points.iter().map(|&p| Circle::new(p, 3, colour.filled())))
                .map_err(err)?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        Ok(())
    })
}

fn series_plot(title: &str, s: &crate::crosscheck::metrics::CaseSeries) -> Result<String> {
    // The channel with the largest error in this case.
    let rel = s.relative_errors();
    let (ch, _) = rel
        .iter()
        .enumerate()
        .fold((0, -1.0), |a, (i, &e)| if e > a.1 { (i, e) } else { a });
    let name = Channel::all()[ch].name();
    let t0 = s.t.first().copied().unwrap_or(0.0);
    let t1 = s.t.last().copied().unwrap_or(1.0).max(t0 + 1e-9);
    let values = s.model.iter().chain(&s.engine).map(|v| v[ch]);
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |a, v| {
        (a.0.min(v), a.1.max(v))
    });
    let pad = ((hi - lo) * 0.1).max(1e-6);
    svg((900, 360), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(
                format!("{title}: {name}, model and engine"),
                ("sans-serif", 16),
            )
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(70)
            .build_cartesian_2d(t0..t1, (lo - pad)..(hi + pad))
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .y_desc(&name)
            .draw()
            .map_err(err)?;
        for (label, rows, colour, width) in [
            ("model", &s.model, COLOURS[0], 3),
            ("engine", &s.engine, COLOURS[1], 1),
        ] {
            chart
                .draw_series(LineSeries::new(
                    s.t.iter().zip(rows.iter()).map(|(t, v)| (*t, v[ch])),
                    colour.stroke_width(width),
                ))
                .map_err(err)?
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        Ok(())
    })
}

fn convergence_plot(r: &ValidationReport) -> Result<String> {
    svg((700, 420), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(
                "constraint probe: relative error against dt (log-log)",
                ("sans-serif", 16),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(-3.1..-2.3, -7.0..-1.0)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("log10 dt (s)")
            .y_desc("log10 relative error")
            .draw()
            .map_err(err)?;
        for (k, c) in r.convergence.iter().enumerate() {
            let colour = COLOURS[k % COLOURS.len()];
            let e = &c.relative_error;
            let points: Vec<(f64, f64)> =
                e.dt.iter()
                    .zip(&e.engine)
                    .map(|(d, v)| (d.log10(), lg(*v)))
                    .collect();
            let order = e
                .fitted_order
                .map(|p| format!("{p:.2}"))
                .unwrap_or("—".into());
            chart
                .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))
                .map_err(err)?
                .label(format!("{} (order {order})", c.case))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour));
            chart
                .draw_series(points.iter().map(|&p| Circle::new(p, 3, colour.filled())))
                .map_err(err)?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        Ok(())
    })
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// `index.html`: self-contained, no network.
pub fn html(r: &ValidationReport, plots: &PlotData) -> Result<String> {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>sagittal validation report</title>\n<style>body{{font-family:sans-serif;\
         max-width:1000px;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px \
         solid #bbb;padding:2px 6px;font-size:13px}}.fail{{color:#b00;font-weight:bold}}\
         </style></head><body>"
    );
    let _ = writeln!(
        s,
        "<h1>sagittal validation report</h1><p>Overall: <b class=\"{}\">{}</b>; seed {}, \
         rapier2d {} ({}).</p>",
        if r.pass { "pass" } else { "fail" },
        verdict(r.pass),
        r.metadata.seed,
        r.metadata.rapier_version,
        r.metadata.precision
    );
    let _ = writeln!(
        s,
        "<table><tr><th>section</th><th>probe</th><th>cases</th><th>max relative error</th>\
         <th>result</th><th>tolerance</th></tr>"
    );
    for sec in &r.sections {
        let _ = writeln!(
            s,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.2e}</td><td class=\"{}\">{}</td><td>{}</td></tr>",
            sec.name,
            sec.probe,
            sec.cases,
            sec.max_relative_error,
            if sec.pass { "pass" } else { "fail" },
            verdict(sec.pass),
            escape(sec.tolerance_rule)
        );
    }
    let _ = writeln!(s, "</table>");
    let _ = writeln!(
        s,
        "<h2>Error per joint and channel</h2>{}",
        channel_plot(r)?
    );
    let _ = writeln!(s, "<h2>Worst cases, model against engine</h2>");
    for (section, label, series) in &plots.worst_series {
        if series.t.len() > 1 {
            let _ = writeln!(
                s,
                "{}",
                series_plot(&format!("{section}: {label}"), series)?
            );
        } else {
            let _ = writeln!(
                s,
                "<p>{section}: {} (a static posture: one instant, no time series).</p>",
                escape(label)
            );
        }
    }
    let _ = writeln!(s, "<h2>Convergence in dt</h2>{}", convergence_plot(r)?);
    if let Some(faults) = &r.faults {
        let _ = writeln!(
            s,
            "<h2>Seeded faults</h2><table><tr><th>fault</th><th>detected</th><th>error</th>\
             <th>tolerance</th></tr>"
        );
        for f in faults {
            let _ = writeln!(
                s,
                "<tr><td>{}</td><td class=\"{}\">{}</td><td>{:.2e}</td><td>{:.0e}</td></tr>",
                f.name,
                if f.detected { "pass" } else { "fail" },
                if f.detected { "yes" } else { "no" },
                f.error,
                f.tolerance
            );
        }
        let _ = writeln!(s, "</table>");
    }
    let _ = writeln!(
        s,
        "<h2>Table 3</h2><pre>{}</pre>",
        escape(&crate::paper::table3_text(&r.paper.table3))
    );
    let _ = writeln!(
        s,
        "<h2>Fig. 5 (case study 1)</h2><pre>{}</pre>{}</body></html>",
        escape(&crate::paper::fig5::text(&r.paper.case_study_1)),
        crate::report::figure::fig5_svg(&r.paper.case_study_1)?
    );
    Ok(s)
}

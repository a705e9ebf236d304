//! `sagittal validate`'s report as a reader meets it: report.md's tables render as tables
//! (every row as many cells as its header), index.html holds what report.md holds, and every
//! reproduce line of either file, run as printed, prints the values the file states.
//! One small run (`--cases 2`) is shared by the tests, kept under cargo's target directory so
//! that a person can open it afterwards.

mod support;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use support::sagittal;

/// The report directory of one `validate --cases 2` run, made once per test binary.
fn report() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("report-pages");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join("report");
        let run = sagittal()
            .args(["validate", "--cases", "2", "--out"])
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(
            run.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        out
    })
}

/// A Markdown table row's cells: split at every `|` that is neither escaped (`\|`) nor inside
/// a code span, as CommonMark's GFM tables do.
fn cells(row: &str) -> Vec<String> {
    let inner = row.trim().trim_start_matches('|');
    let inner = inner.strip_suffix('|').unwrap_or(inner);
    let mut out = vec![String::new()];
    let (mut code, mut escaped) = (false, false);
    for c in inner.chars() {
        match c {
            _ if escaped => {
                escaped = false;
                out.last_mut().unwrap().push(c);
            }
            '\\' => {
                escaped = true;
                out.last_mut().unwrap().push(c);
            }
            '`' => {
                code = !code;
                out.last_mut().unwrap().push(c);
            }
            '|' if !code => out.push(String::new()),
            _ => out.last_mut().unwrap().push(c),
        }
    }
    out.into_iter().map(|c| c.trim().to_string()).collect()
}

/// Every table of a Markdown text: runs of lines starting with `|`, outside code fences.
fn tables(markdown: &str) -> Vec<Vec<&str>> {
    let mut out: Vec<Vec<&str>> = Vec::new();
    let mut fenced = false;
    let mut current: Vec<&str> = Vec::new();
    for line in markdown.lines() {
        if line.starts_with("```") {
            fenced = !fenced;
        }
        if !fenced && line.starts_with('|') {
            current.push(line);
        } else if !current.is_empty() {
            out.push(std::mem::take(&mut current));
        }
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

#[test]
fn report_md_tables_have_as_many_cells_in_every_row_as_in_their_header() {
    let md = std::fs::read_to_string(report().join("report.md")).unwrap();
    let tables = tables(&md);
    // The sections, the worst-case channels of each of the four sections, the convergence:
    // a table lost (not starting with `|`) would pass the cell count unseen.
    assert!(tables.len() >= 6, "{} tables in\n{md}", tables.len());
    for table in &tables {
        assert!(
            table.len() >= 3,
            "a header, a delimiter and a row: {table:#?}"
        );
        let header = cells(table[0]);
        let delimiter = cells(table[1]);
        assert!(
            delimiter.iter().all(|c| {
                let c = c.trim_matches(':');
                !c.is_empty() && c.chars().all(|ch| ch == '-')
            }),
            "not a delimiter row: {}",
            table[1]
        );
        for row in table {
            let n = cells(row).len();
            assert_eq!(
                n,
                header.len(),
                "{n} cells, header {} ({}):\n{row}",
                header.len(),
                table[0]
            );
        }
        assert_eq!(delimiter.len(), header.len());
    }
}

/// The worst-case items of report.md (`- **section**: …`), as their text.
fn worst_cases_md(md: &str) -> Vec<String> {
    md.lines()
        .skip_while(|l| *l != "## Worst cases")
        .take_while(|l| !l.starts_with("## Channels"))
        .filter_map(|l| l.strip_prefix("- "))
        .map(String::from)
        .collect()
}

/// The worst-case items of index.html, each written as report.md writes it: `<b>` as `**`,
/// `<code>` as backticks, the item's figure left out, entities decoded.
fn worst_cases_html(html: &str) -> Vec<String> {
    let heading = "<h2>Worst cases</h2>";
    let start = html.find(heading).expect("a worst-cases section") + heading.len();
    let end = html[start..].find("<h2>").map_or(html.len(), |e| start + e);
    let list = &html[start..end];
    list.split("<li>")
        .skip(1)
        .map(|item| {
            let item = item.split("</li>").next().unwrap();
            let item = match item.split_once("<figure") {
                Some((text, rest)) => {
                    format!("{text}{}", rest.split_once("</figure>").map_or("", |r| r.1))
                }
                None => item.to_string(),
            };
            unescape(
                &item
                    .replace("<b>", "**")
                    .replace("</b>", "**")
                    .replace("<code>", "`")
                    .replace("</code>", "`"),
            )
            .trim_end()
            .to_string()
        })
        .collect()
}

/// What a worst-case item states: the section, the worst channel and instant with the model's
/// and the engine's values there, and the two command lines that reproduce them.
struct Stated {
    section: String,
    channel: String,
    t: f64,
    model: f64,
    engine: f64,
    lines: [String; 2],
}

fn stated(item: &str) -> Option<Stated> {
    let section = item.strip_prefix("**")?.split_once("**")?.0.to_string();
    let (_, at) = item.split_once("(worst at ")?;
    let (at, _) = at.split_once(')')?;
    // `knee.moment t = 0.5 s: model 12.3, engine 12.4`
    let (channel, rest) = at.split_once(" t = ")?;
    let (t, rest) = rest.split_once(" s: model ")?;
    let (model, engine) = rest.split_once(", engine ")?;
    let code: Vec<&str> = item.split('`').skip(1).step_by(2).collect();
    assert_eq!(code.len(), 2, "two command lines in {item}");
    Some(Stated {
        section,
        channel: channel.into(),
        t: t.parse().ok()?,
        model: model.parse().ok()?,
        engine: engine.parse().ok()?,
        lines: [code[0].to_string(), code[1].to_string()],
    })
}

/// The value of `channel` at `t` in a printout of `static`, `dynamic` or `simulate`, with half
/// a unit of its last printed digit: the joint table's Fx, Fy (0.1 N) and M (0.01 N·m), the
/// L5/S1 line's compression and shear (0.1 N); for a motion, in the block of instant `t`.
fn printed(text: &str, channel: &str, t: f64) -> (f64, f64) {
    let block = if text.contains("\nt = ") {
        text.split("\nt = ")
            .skip(1)
            .find(|b| {
                let at: f64 = b.split(' ').next().unwrap().parse().unwrap();
                (at - t).abs() <= 5e-5
            })
            .unwrap_or_else(|| panic!("no instant t = {t} in\n{text}"))
    } else {
        text
    };
    let (joint, quantity) = channel.split_once('.').unwrap();
    if quantity == "compression" || quantity == "shear" {
        let line = block
            .lines()
            .find(|l| l.trim_start().starts_with("L5/S1:"))
            .expect("the L5/S1 line");
        let words: Vec<&str> = line.split([' ', ',']).filter(|w| !w.is_empty()).collect();
        let k = words.iter().position(|w| *w == quantity).expect(quantity);
        return (words[k + 1].parse().unwrap(), 0.05);
    }
    let label = sagittal_model::Joint::ALL
        .iter()
        .find(|j| j.name() == joint)
        .expect("a joint")
        .label();
    for line in block.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        let Some(k) = words.iter().position(|w| *w == label) else {
            continue;
        };
        let numbers: Vec<f64> = words[k + 1..]
            .iter()
            .map_while(|w| w.parse().ok())
            .collect();
        if numbers.len() == 5 {
            return match quantity {
                "fx" => (numbers[2], 0.05),
                "fy" => (numbers[3], 0.05),
                "moment" => (numbers[4], 0.005),
                other => panic!("no column for {other}"),
            };
        }
    }
    panic!("no {label} row at t = {t} in\n{block}")
}

/// Every reproduce line of report.md and of index.html, run as printed (with the binary
/// under test as `sagittal`), exits 0 and prints the model's and the engine's values the
/// file states at its worst channel and instant, to the last digit the printout carries (the
/// file states them in full). The two files state the same cases in the same words.
#[test]
fn every_reproduce_line_of_either_file_prints_the_values_it_states() {
    let md = std::fs::read_to_string(report().join("report.md")).unwrap();
    let html = std::fs::read_to_string(report().join("index.html")).unwrap();
    let (from_md, from_html) = (worst_cases_md(&md), worst_cases_html(&html));
    assert_eq!(
        from_md, from_html,
        "the worst cases differ between the files"
    );
    for (file, items) in [("report.md", &from_md), ("index.html", &from_html)] {
        let stated: Vec<Stated> = items.iter().filter_map(|i| stated(i)).collect();
        assert_eq!(
            stated.len(),
            5,
            "{file}: a worst case with its values per section"
        );
        for s in &stated {
            for (line, value) in s.lines.iter().zip([s.model, s.engine]) {
                let words: Vec<&str> = line.split(' ').collect();
                assert_eq!(words[0], "sagittal", "{file}: {line}");
                assert!(
                    !line.contains(['\'', '"']),
                    "{file}: quoted words in {line}"
                );
                let run = sagittal().args(&words[1..]).output().unwrap();
                let out = String::from_utf8_lossy(&run.stdout);
                assert_eq!(
                    run.status.code(),
                    Some(0),
                    "{file}, {}: `{line}` exits {:?}: {}",
                    s.section,
                    run.status.code(),
                    String::from_utf8_lossy(&run.stderr)
                );
                let (got, half) = printed(&out, &s.channel, s.t);
                assert!(
                    (got - value).abs() <= half * (1.0 + 1e-9) + 1e-9 * value.abs(),
                    "{file}, {}: `{line}` prints {} = {got} at t = {}, the file states {value}",
                    s.section,
                    s.channel,
                    s.t
                );
            }
        }
    }
}

#[test]
fn the_cell_splitter_counts_as_a_renderer_does() {
    assert_eq!(cells("| a | b |").len(), 2);
    assert_eq!(cells("| O(dt\\*\\|omega\\|) | b |").len(), 2);
    assert_eq!(cells("| `a|b` | c |").len(), 2);
    assert_eq!(cells("| O(dt*|omega|) | b |").len(), 4);
}

/// The headless Chromium to test with: `$SAGITTAL_CHROMIUM`, else `chromium` or
/// `chromium-browser` on the PATH.
fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("SAGITTAL_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .flat_map(|dir| ["chromium", "chromium-browser"].map(|n| dir.join(n)))
        .find(|p| p.is_file())
}

/// The viewport a reader's laptop gives the report.
const WIDTH: u32 = 1024;

/// Runs headless Chromium on `url` with `extra` (`--dump-dom`, `--screenshot=…`), returning
/// its standard output. Its own profile directory each time, nothing fetched from the network.
fn browse(browser: &Path, url: &str, height: u32, extra: &[String]) -> String {
    try_browse(browser, url, height, extra).unwrap_or_else(|e| panic!("{e}"))
}

/// [`browse`], its failure as a message.
fn try_browse(browser: &Path, url: &str, height: u32, extra: &[String]) -> Result<String, String> {
    let profile = tempfile::tempdir().map_err(|e| e.to_string())?;
    let out = std::process::Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--hide-scrollbars",
            "--virtual-time-budget=10000",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg(format!("--window-size={WIDTH},{height}"))
        .args(extra)
        .arg(url)
        .output()
        .map_err(|e| format!("{}: {e}", browser.display()))?;
    if !out.status.success() {
        return Err(format!(
            "{} failed: {}",
            browser.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// A screenshot of `url` put at `dest` whole or not at all: the browser writes a temporary
/// beside `dest`, which is renamed over it only once it is a PNG of the viewport's width; on
/// any failure the earlier screen stays as it was and the temporary is removed. Returns the
/// picture's size.
fn screenshot(browser: &Path, url: &str, height: u32, dest: &Path) -> Result<(u32, u32), String> {
    let dir = dest.parent().expect("a screen's directory");
    let temp = tempfile::Builder::new()
        .prefix(".screen-")
        // Chromium picks the format by the extension.
        .suffix(".png")
        .tempfile_in(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    try_browse(
        browser,
        url,
        height,
        &[format!("--screenshot={}", temp.path().display())],
    )?;
    let bytes = std::fs::read(temp.path()).map_err(|e| e.to_string())?;
    let size = png_size(&bytes).ok_or_else(|| format!("{}: not a PNG", dest.display()))?;
    if size.0 != WIDTH {
        return Err(format!(
            "{}: {} px wide, not {WIDTH}",
            dest.display(),
            size.0
        ));
    }
    temp.persist(dest).map_err(|e| e.to_string())?;
    Ok(size)
}

/// Measures the page from inside after it loads: the document's width, every element's right
/// edge, each plot's box, the headings, and every error the page raised (a script error or a
/// resource that failed to load). The report has no scripts; this one goes into a copy only.
const PROBE: &str = r#"<script>
window.__errors = [];
addEventListener('error', e => __errors.push(String(e.message || (e.target && (e.target.src || e.target.href)))), true);
addEventListener('load', () => {
  const d = document.documentElement;
  const out = {width: d.scrollWidth, height: d.scrollHeight, errors: __errors, wide: [], plots: [], headings: []};
  for (const el of document.body.querySelectorAll('*')) {
    const r = el.getBoundingClientRect();
    // Past the viewport's edge, or content wider than its own box (cut off, or scrolled
    // inside it, where the page's width does not show it).
    // (HTML boxes only: an SVG element's client box is not its drawn extent.)
    const inner = !(el instanceof SVGElement) && el.clientWidth > 0 && el.scrollWidth > el.clientWidth + 1;
    if (r.right > innerWidth + 0.5 || inner) out.wide.push(el.tagName + ' to ' + Math.round(Math.max(r.right, r.left + el.scrollWidth)) + ' px: ' + (el.textContent || '').slice(0, 60));
  }
  for (const f of document.querySelectorAll('figure.plot')) {
    const s = f.querySelector('svg');
    const r = s ? s.getBoundingClientRect() : {width: 0, height: 0};
    out.plots.push({width: r.width, height: r.height, marks: s ? s.querySelectorAll('circle,polyline,path,line,polygon,rect').length : 0});
  }
  for (const h of document.querySelectorAll('h1, h2, h3')) out.headings.push(h.textContent.trim());
  // A number broken over two lines of its cell (issue 25: "1.91e-" over "3").
  out.broken = [];
  for (const td of document.querySelectorAll('td')) {
    const range = document.createRange();
    for (const word of td.textContent.split(/\s+/).filter(w => /[0-9]/.test(w) && /[-.,]/.test(w))) {
      const n = [...td.querySelectorAll('span.n')].find(s => s.textContent === word);
      if (!n) { out.broken.push('not kept whole: ' + word); continue; }
      range.selectNodeContents(n);
      const lines = new Set([...range.getClientRects()].map(r => Math.round(r.top)));
      if (lines.size > 1) out.broken.push(word);
    }
  }
  const p = document.createElement('pre');
  p.id = 'probe';
  p.textContent = JSON.stringify(out);
  document.body.appendChild(p);
});
</script>"#;

fn unescape(html: &str) -> String {
    html.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&")
}

/// Every `<figure class="plot">…</figure>` of the report, in order.
fn plot_figures(html: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = html;
    while let Some(start) = rest.find("<figure class=\"plot\">") {
        let end = rest[start..].find("</figure>").expect("closed figure") + start + 9;
        out.push(&rest[start..end]);
        rest = &rest[end..];
    }
    out
}

/// A PNG's width and height, from its IHDR chunk; `None` for anything else.
fn png_size(bytes: &[u8]) -> Option<(u32, u32)> {
    if bytes.len() <= 24 || &bytes[1..4] != b"PNG" {
        return None;
    }
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    Some((be(&bytes[16..20]), be(&bytes[20..24])))
}

#[test]
fn index_html_reads_in_a_real_browser_at_1024_px() {
    let browser = chromium();
    if !support::tool_present(
        "chromium",
        browser.is_some(),
        "apt-get install chromium, or SAGITTAL_CHROMIUM=PATH",
    ) {
        return;
    }
    let browser = browser.expect("present");
    let dir = report();
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(
        !html.contains("<script"),
        "the report itself runs no scripts"
    );
    let probe_dir = tempfile::tempdir().unwrap();
    let probed = probe_dir.path().join("index.html");
    std::fs::write(
        &probed,
        html.replacen("<head>", &format!("<head>{PROBE}"), 1),
    )
    .unwrap();
    let dom = browse(
        &browser,
        &format!("file://{}", probed.display()),
        2000,
        &["--dump-dom".into()],
    );
    let start = dom.find("<pre id=\"probe\">").expect("the probe ran") + 16;
    let end = dom[start..].find("</pre>").unwrap() + start;
    let page: serde_json::Value = serde_json::from_str(&unescape(&dom[start..end])).unwrap();

    assert_eq!(page["errors"], serde_json::json!([]), "errors on the page");
    assert!(
        page["width"].as_u64().unwrap() <= u64::from(WIDTH),
        "the page is {} px wide",
        page["width"]
    );
    assert_eq!(page["wide"], serde_json::json!([]), "wider than {WIDTH} px");
    assert_eq!(
        page["broken"],
        serde_json::json!([]),
        "numbers broken over lines"
    );
    let figures = plot_figures(&html);
    let boxes = page["plots"].as_array().unwrap();
    // The per-channel errors, the convergence, Fig. 5 and a worst case per section.
    assert!(figures.len() >= 7, "{} plots", figures.len());
    assert_eq!(boxes.len(), figures.len());
    for (i, b) in boxes.iter().enumerate() {
        let (w, h) = (b["width"].as_f64().unwrap(), b["height"].as_f64().unwrap());
        assert!(w > 300.0 && h > 150.0, "plot {i} rendered {w}×{h}");
        assert!(
            b["marks"].as_u64().unwrap() > 10,
            "plot {i} draws nothing: {b}"
        );
    }
    // Every heading of report.md, as a heading of the page.
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    let headings: Vec<&str> = page["headings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|h| h.as_str().unwrap())
        .collect();
    for line in md.lines().filter(|l| l.starts_with('#')) {
        let title = line.trim_start_matches('#').trim();
        assert!(
            headings.contains(&title),
            "report.md's section {title:?} is not in index.html ({headings:?})"
        );
    }

    // Screenshots for a person to look at: the whole page, and each plot alone.
    let screens = dir.join("screens");
    std::fs::create_dir_all(&screens).unwrap();
    let height = page["height"].as_u64().unwrap().min(30_000) as u32;
    let shot = screens.join("page.png");
    screenshot(
        &browser,
        &format!("file://{}", dir.join("index.html").display()),
        height,
        &shot,
    )
    .unwrap();
    for (i, (figure, b)) in figures.iter().zip(boxes).enumerate() {
        let page = screens.join(format!("plot-{}.html", i + 1));
        let style = html
            .split_once("<style>")
            .and_then(|(_, rest)| rest.split_once("</style>"))
            .map_or("", |(css, _)| css);
        std::fs::write(
            &page,
            format!("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><style>{style}</style></head><body>{figure}</body></html>"),
        )
        .unwrap();
        let shot = screens.join(format!("plot-{}.png", i + 1));
        let h = b["height"].as_f64().unwrap() as u32 + 160;
        let size = screenshot(&browser, &format!("file://{}", page.display()), h, &shot);
        std::fs::remove_file(&page).unwrap();
        assert_eq!(size, Ok((WIDTH, h)), "{}", shot.display());
    }
    eprintln!("screenshots in {}", screens.display());
}

#[test]
fn a_failed_screenshot_leaves_the_earlier_screen_as_it_was() {
    // Stand-in browsers that fail as a real one can: half a picture and a failure, and a
    // "success" that wrote something other than a PNG.
    let dir = tempfile::tempdir().unwrap();
    let screens = dir.path().join("screens");
    std::fs::create_dir(&screens).unwrap();
    let dest = screens.join("plot-1.png");
    std::fs::write(&dest, "the earlier screen").unwrap();
    for (name, script) in [
        ("crashes", "printf '\\211PNG half' > \"$shot\"; exit 1"),
        ("writes-text", "echo 'not a picture' > \"$shot\""),
    ] {
        let browser = dir.path().join(name);
        std::fs::write(
            &browser,
            format!(
                "#!/bin/sh\nfor a; do case $a in --screenshot=*) shot=${{a#--screenshot=}};; esac; done\n{script}\n"
            ),
        )
        .unwrap();
        use std::os::unix::fs::PermissionsExt as _;
        std::fs::set_permissions(&browser, std::fs::Permissions::from_mode(0o755)).unwrap();
        let result = screenshot(&browser, "file:///nothing", 100, &dest);
        assert!(result.is_err(), "{name}: {result:?}");
        assert_eq!(
            std::fs::read(&dest).unwrap(),
            b"the earlier screen",
            "{name}"
        );
        let left: Vec<_> = std::fs::read_dir(&screens).unwrap().collect();
        assert_eq!(left.len(), 1, "{name}: a temporary left");
    }
}

/// Measures every SVG of the page after it loads: its box, and each text's box as the browser
/// draws it (transforms included: the y axis's turned description), reported per figure with
/// the texts that run past the figure's right or left edge or past the page, and the pairs of
/// texts that overlap by more than a pixel each way.
const FIGURE_PROBE: &str = r#"<script>
addEventListener('load', () => {
  const out = [];
  for (const div of document.querySelectorAll('div.fig')) {
    const s = div.querySelector('svg');
    const r = s.getBoundingClientRect();
    const texts = [...s.querySelectorAll('text')].map(t => ({b: t.getBoundingClientRect(), s: t.textContent.trim()})).filter(t => t.s && t.b.width > 0);
    const cut = texts.filter(t => t.b.right > Math.min(r.right, innerWidth) + 0.5 || t.b.left < r.left - 0.5 || t.b.top < r.top - 0.5 || t.b.bottom > r.bottom + 0.5).map(t => t.s);
    const overlaps = [];
    for (let i = 0; i < texts.length; i++) for (let j = i + 1; j < texts.length; j++) {
      const a = texts[i].b, b = texts[j].b;
      const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
      const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
      if (w > 1 && h > 1) overlaps.push(texts[i].s + ' / ' + texts[j].s);
    }
    out.push({name: div.dataset.name, width: r.width, right: r.right, height: r.height, texts: texts.length, cut, overlaps});
  }
  const p = document.createElement('pre');
  p.id = 'probe';
  p.textContent = JSON.stringify(out);
  document.body.appendChild(p);
});
</script>"#;

/// Every kind of figure the binary writes — `static --figure`, `max-load --figure`, `dynamic
/// --plot`, `max-load --dynamic --plot`, `critical --plot` (SI and US), `reproduce fig5
/// --plot` and each plot of the report — opened in Chromium at 1024 px as a reader opens
/// it: no wider than the page, no text past its edges, no two texts over each other; a
/// screenshot of each is written for a person to look at (the path is printed).
#[test]
fn every_figure_fits_1024_px_with_no_text_cut_or_over_another() {
    let browser = chromium();
    if !support::tool_present(
        "chromium",
        browser.is_some(),
        "apt-get install chromium, or SAGITTAL_CHROMIUM=PATH",
    ) {
        return;
    }
    let browser = browser.expect("present");
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("figure-screens");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let lift = [
        "--from",
        "90,90,10,-90,-90,-90",
        "--to",
        "90,90,80,-90,-90,-90",
        "--duration",
        "2",
    ];
    let floor_grip = ["--posture", "50,125,-20,-130,-110,-155"];
    let runs: Vec<(&str, Vec<&str>)> = vec![
        (
            "static",
            [&floor_grip[..], &["--load", "200", "--figure"]].concat(),
        ),
        (
            "static-us",
            [
                &floor_grip[..],
                &["--load", "45", "--units", "us", "--figure"],
            ]
            .concat(),
        ),
        (
            "max-load",
            vec!["--posture", "80,145,55,-100,-60,-60", "--figure"],
        ),
        (
            "dynamic",
            [&lift[..], &["--load", "450", "--plot"]].concat(),
        ),
        (
            "dynamic-us",
            [&lift[..], &["--load", "45", "--units", "us", "--plot"]].concat(),
        ),
        (
            "max-load-dynamic",
            [&["--dynamic"], &lift[..], &["--plot"]].concat(),
        ),
        (
            "critical",
            vec!["--range", "floor-knuckle", "--load", "100", "--plot"],
        ),
        (
            "critical-us",
            vec![
                "--range",
                "floor-knuckle",
                "--load",
                "20",
                "--units",
                "us",
                "--plot",
            ],
        ),
        ("fig5", vec!["fig5", "--plot"]),
    ];
    let mut figures: Vec<(String, String)> = Vec::new();
    for (name, args) in &runs {
        let command = match *name {
            "fig5" => "reproduce",
            n if n.starts_with("max-load") => "max-load",
            n => n.trim_end_matches("-us"),
        };
        let file = dir.join(format!("{name}.svg"));
        let run = sagittal()
            .arg(command)
            .args(args)
            .arg(&file)
            .output()
            .unwrap();
        assert_eq!(
            run.status.code(),
            Some(0),
            "{name}: {}",
            String::from_utf8_lossy(&run.stderr)
        );
        figures.push((name.to_string(), std::fs::read_to_string(&file).unwrap()));
    }
    let html = std::fs::read_to_string(report().join("index.html")).unwrap();
    for (i, f) in plot_figures(&html).iter().enumerate() {
        let start = f.find("<svg").expect("an inline SVG");
        let end = f.rfind("</svg>").expect("closed SVG") + 6;
        figures.push((format!("report-plot-{}", i + 1), f[start..end].to_string()));
    }

    let page = |body: &str, probe: &str| {
        format!("<!DOCTYPE html><html><head><meta charset=\"utf-8\">{probe}<style>body{{margin:0}}div.fig{{margin:0 0 8px 0}}</style></head><body>{body}</body></html>")
    };
    let body: String = figures
        .iter()
        .map(|(name, svg)| format!("<div class=\"fig\" data-name=\"{name}\">{svg}</div>"))
        .collect();
    let probed = dir.join("probe.html");
    std::fs::write(&probed, page(&body, FIGURE_PROBE)).unwrap();
    let dom = browse(
        &browser,
        &format!("file://{}", probed.display()),
        2000,
        &["--dump-dom".into()],
    );
    std::fs::remove_file(&probed).unwrap();
    let start = dom.find("<pre id=\"probe\">").expect("the probe ran") + 16;
    let end = dom[start..].find("</pre>").unwrap() + start;
    let measured: serde_json::Value = serde_json::from_str(&unescape(&dom[start..end])).unwrap();
    let measured = measured.as_array().unwrap();
    assert_eq!(measured.len(), figures.len());
    let mut faults = Vec::new();
    for m in measured {
        let name = m["name"].as_str().unwrap();
        if m["right"].as_f64().unwrap() > f64::from(WIDTH) + 0.5 {
            faults.push(format!("{name}: {} px wide", m["width"]));
        }
        if m["texts"].as_u64().unwrap() < 3 {
            faults.push(format!("{name}: {} texts", m["texts"]));
        }
        for c in m["cut"].as_array().unwrap() {
            faults.push(format!("{name}: text past the edge: {c}"));
        }
        for o in m["overlaps"].as_array().unwrap() {
            faults.push(format!("{name}: texts over each other: {o}"));
        }
    }
    // Screenshots, one figure a page, before any assertion: a failure is looked at too.
    for ((name, svg), m) in figures.iter().zip(measured) {
        let one = dir.join(format!("{name}.html"));
        std::fs::write(&one, page(&format!("<div class=\"fig\">{svg}</div>"), "")).unwrap();
        let h = m["height"].as_f64().unwrap().ceil() as u32 + 16;
        let shot = dir.join(format!("{name}.png"));
        let size = screenshot(&browser, &format!("file://{}", one.display()), h, &shot);
        std::fs::remove_file(&one).unwrap();
        assert_eq!(size, Ok((WIDTH, h)), "{}", shot.display());
    }
    eprintln!("screenshots of every figure in {}", dir.display());
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}

/// One numbering of the cases: every "at (case, t s)" cell of report.md's Channels tables
/// names its case by the label the section's cases carry (report.json's `case_errors`), the
/// very case report.json's `worst.case` index points at — not an index counted from 0 beside
/// labels counted from 1 (issue 25: "case 4" was "random motion 3").
#[test]
fn the_channels_tables_name_each_case_as_the_rest_of_the_report_does() {
    let md = std::fs::read_to_string(report().join("report.md")).unwrap();
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(report().join("report.json")).unwrap())
            .unwrap();
    let mut checked = 0;
    for sec in json["sections"].as_array().unwrap() {
        let name = sec["name"].as_str().unwrap();
        let labels: Vec<&str> = sec["case_errors"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["label"].as_str().unwrap())
            .collect();
        let heading = format!("### {name}\n");
        let start = md.find(&heading).unwrap_or_else(|| panic!("no {heading}")) + heading.len();
        let table: Vec<&str> = md[start..]
            .lines()
            .skip_while(|l| !l.starts_with('|'))
            .take_while(|l| l.starts_with('|'))
            .skip(2)
            .collect();
        let channels = sec["channels"].as_array().unwrap();
        assert_eq!(table.len(), channels.len(), "{name}");
        for (row, ch) in table.iter().zip(channels) {
            let at = &cells(row)[2];
            let (label, t) = at.rsplit_once(", ").unwrap_or_else(|| panic!("{at}"));
            let index = ch["worst"]["case"].as_u64().unwrap() as usize;
            assert_eq!(label, labels[index], "{name}, {row}");
            let t: f64 = t.parse().unwrap();
            assert!(
                (t - ch["worst"]["t"].as_f64().unwrap()).abs() <= 5e-4,
                "{row}"
            );
            checked += 1;
        }
    }
    assert!(
        checked >= 99,
        "{checked} rows: 23 channels in four sections, 7 in the replay"
    );
}

/// Each section's worst case says which rule picked it, and every worst case has its plot in
/// index.html — the replay's (moments only) included.
#[test]
fn every_worst_case_says_how_it_was_picked_and_has_its_plot() {
    let md = std::fs::read_to_string(report().join("report.md")).unwrap();
    let items = worst_cases_md(&md);
    assert_eq!(items.len(), 5, "{items:?}");
    // The preset's stature as it carries it (175.9 cm), not its f64 quotient's digits.
    assert!(md.contains(" --stature 1.759 "), "{md}");
    assert!(!md.contains("1.7590000000000001"));
    for item in &items {
        assert!(
            item.contains("Picked by the largest error relative to its case's own tolerance")
                || item.contains("Picked as the first case whose probe failed"),
            "no rule in {item}"
        );
    }
    let html = std::fs::read_to_string(report().join("index.html")).unwrap();
    let heading = "<h2>Worst cases</h2>";
    let start = html.find(heading).unwrap() + heading.len();
    let end = html[start..].find("<h2>").unwrap() + start;
    let list: Vec<&str> = html[start..end].split("<li>").skip(1).collect();
    assert_eq!(list.len(), 5);
    for item in list {
        assert!(
            item.contains("<figure class=\"plot\">"),
            "no plot: {}",
            &item[..200.min(item.len())]
        );
    }
}

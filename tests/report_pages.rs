//! `sagittal validate`'s report as a reader meets it: report.md's tables render as tables
//! (every row as many cells as its header), and index.html holds what report.md holds.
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

#[test]
fn the_cell_splitter_counts_as_a_renderer_does() {
    assert_eq!(cells("| a | b |").len(), 2);
    assert_eq!(cells("| O(dt\\*\\|omega\\|) | b |").len(), 2);
    assert_eq!(cells("| `a|b` | c |").len(), 2);
    assert_eq!(cells("| O(dt*|omega|) | b |").len(), 4);
}

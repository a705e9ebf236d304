//! `index.html`: the document's blocks as one self-contained page (inline SVG, no scripts, no
//! network), the figures drawn under their captions.

use std::fmt::Write as _;

use anyhow::Result;
use plotters::style::RGBColor;

use super::document::{Block, Figure, Span};
use super::{draw, COLOURS};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn colour_css(c: RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

fn class(pass: bool) -> &'static str {
    if pass {
        "pass"
    } else {
        "fail"
    }
}

fn spans(s: &[Span]) -> String {
    s.iter()
        .map(|span| match span {
            Span::Text(t) => escape(t),
            Span::Code(t) => format!("<code>{}</code>", escape(t)),
            Span::Strong(t) => format!("<b>{}</b>", escape(t)),
            Span::Verdict { text, pass, strong } => {
                let tag = if *strong { "b" } else { "span" };
                format!("<{tag} class=\"{}\">{}</{tag}>", class(*pass), escape(text))
            }
            // A swatch of the plot's colour before its legend's text.
            Span::Key { colour, text } => format!(
                "<span class=\"key\" style=\"background:{}\"></span>{}",
                colour_css(COLOURS[colour % COLOURS.len()]),
                escape(text)
            ),
        })
        .collect()
}

/// `html` (a cell's, tags and text) with every word that holds a digit kept on one line
/// (`<span class="n">`): a browser breaks a narrow cell after a hyphen, and a number such as
/// `1.91e-3` must not read as "1.91e-" over "3". Words are runs between spaces outside tags.
fn unbroken_numbers(html: &str) -> String {
    let mut out = String::with_capacity(html.len() + 32);
    let mut word = String::new();
    let mut in_tag = false;
    let flush = |word: &mut String, out: &mut String| {
        if word.chars().any(|c| c.is_ascii_digit()) && word.contains(['-', '−', '.', ',']) {
            let _ = write!(out, "<span class=\"n\">{word}</span>");
        } else {
            out.push_str(word);
        }
        word.clear();
    };
    for ch in html.chars() {
        match ch {
            '<' => {
                flush(&mut word, &mut out);
                in_tag = true;
                out.push(ch);
            }
            '>' if in_tag => {
                in_tag = false;
                out.push(ch);
            }
            _ if in_tag => out.push(ch),
            ' ' => {
                flush(&mut word, &mut out);
                out.push(ch);
            }
            _ => word.push(ch),
        }
    }
    flush(&mut word, &mut out);
    out
}

fn figure(f: &Figure) -> Result<String> {
    Ok(format!(
        "<figure class=\"plot\">{}<figcaption>{}</figcaption></figure>\n",
        draw(&f.plot)?,
        spans(&f.caption)
    ))
}

fn block(b: &Block) -> Result<String> {
    Ok(match b {
        Block::Heading(level, text) => format!("<h{level}>{}</h{level}>\n", escape(text)),
        Block::Paragraph(s) => format!("<p>{}</p>\n", spans(s)),
        Block::List(items) => {
            let mut out = String::from("<ul>\n");
            for (s, f) in items {
                let plot = f.as_ref().map(figure).transpose()?.unwrap_or_default();
                let _ = writeln!(out, "<li>{}{plot}</li>", spans(s));
            }
            out.push_str("</ul>\n");
            out
        }
        Block::Table { header, rows } => {
            let mut out = String::from("<div class=\"wide\"><table><tr>");
            for h in header {
                let _ = write!(out, "<th>{}</th>", escape(h));
            }
            out.push_str("</tr>\n");
            for row in rows {
                out.push_str("<tr>");
                for c in row {
                    let _ = write!(out, "<td>{}</td>", unbroken_numbers(&spans(c)));
                }
                out.push_str("</tr>\n");
            }
            out.push_str("</table></div>\n");
            out
        }
        Block::Preformatted(text) => format!("<pre>{}</pre>\n", escape(text)),
        Block::Figure(f) => figure(f)?,
    })
}

const STYLE: &str = "body{font-family:sans-serif;max-width:960px;margin:1em auto;padding:0 \
    12px;line-height:1.35}table{border-collapse:collapse;margin:.5em 0}td,th{border:1px \
    solid #bbb;padding:2px 6px;font-size:13px;vertical-align:top}th{background:#eee}\
    .wide{max-width:100%;overflow-x:auto}code{font-size:12px;overflow-wrap:anywhere;\
    word-break:break-all}pre{font-size:10px;white-space:pre-wrap;overflow-wrap:anywhere}\
    figure{margin:1em 0}figure svg{display:block;max-width:100%;height:auto}\
    figcaption{font-size:13px;margin-top:.3em}.fail{color:#b00;font-weight:bold}\
    .key{display:inline-block;width:14px;height:10px;margin:0 4px 0 10px}\
    li{margin-bottom:.6em}.n{white-space:nowrap}";

/// The document as `index.html`.
pub fn html(doc: &[Block]) -> Result<String> {
    let mut s = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width\">\
         <title>sagittal validation report</title>\n<style>{STYLE}</style></head><body>\n"
    );
    for b in doc {
        s.push_str(&block(b)?);
    }
    s.push_str("</body></html>\n");
    Ok(s)
}

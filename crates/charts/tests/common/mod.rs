//! SVG helpers shared by the chart tests.

// Each test binary uses its own subset of these helpers.
#![allow(dead_code)]

/// Text contents of all `<text>` elements, entities decoded.
pub fn texts(svg: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find("<text") {
        rest = &rest[i..];
        let (Some(open_end), Some(close)) = (rest.find('>'), rest.find("</text>")) else {
            break;
        };
        let raw = rest[open_end + 1..close].trim();
        out.push(
            raw.replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&quot;", "\"")
                .replace("&amp;", "&"),
        );
        rest = &rest[close + 7..];
    }
    out
}

/// The full start tags of all elements named `name`.
pub fn tags<'a>(svg: &'a str, name: &str) -> Vec<&'a str> {
    let pat = format!("<{name} ");
    svg.match_indices(&pat)
        .filter_map(|(i, _)| svg[i..].find('>').map(|e| &svg[i..i + e + 1]))
        .collect()
}

/// The value of attribute `name` in a start tag.
pub fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let pat = format!(" {name}=\"");
    let i = tag.find(&pat)? + pat.len();
    let e = tag[i..].find('"')?;
    Some(&tag[i..i + e])
}

/// The `points` attribute of a polyline or polygon tag as integer pixels.
pub fn points(tag: &str) -> Vec<(i32, i32)> {
    attr(tag, "points")
        .unwrap_or("")
        .split_whitespace()
        .filter_map(|p| {
            let (x, y) = p.split_once(',')?;
            Some((x.parse().ok()?, y.parse().ok()?))
        })
        .collect()
}

/// A colour as the SVG backend writes it: `#RRGGBB`.
pub fn hex(c: plotters::style::RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// Some element named `name` is filled with `color`.
pub fn has_fill(svg: &str, name: &str, color: plotters::style::RGBColor) -> bool {
    let c = hex(color);
    tags(svg, name)
        .iter()
        .any(|t| attr(t, "fill") == Some(c.as_str()))
}

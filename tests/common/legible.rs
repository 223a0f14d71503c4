//! Whether an SVG picture can be read: every text's box, computed from its font size and its
//! length, inside the viewBox, clear of every other text's box, and clear of every point where
//! two drawn line segments cross. Reads the SVG the project writes (one element after another,
//! no groups); knows `<text>` (with `text-anchor` and a `rotate` transform), `<line>`,
//! `<polyline>` and `<path>` made of `M` and `L` commands, and the root's `viewBox` and
//! `font-size`.

/// An axis-aligned box: left, top, right, bottom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Boxed {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

impl Boxed {
    fn overlaps(&self, o: &Boxed) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }

    fn holds(&self, (x, y): (f64, f64)) -> bool {
        self.x0 < x && x < self.x1 && self.y0 < y && y < self.y1
    }

    fn within(&self, o: &Boxed) -> bool {
        self.x0 >= o.x0 && self.x1 <= o.x1 && self.y0 >= o.y0 && self.y1 <= o.y1
    }

    /// Whether the segment `a`-`b` passes through the box.
    pub fn meets(&self, a: (f64, f64), b: (f64, f64)) -> bool {
        if self.holds(a) || self.holds(b) {
            return true;
        }
        let corners = [
            (self.x0, self.y0),
            (self.x1, self.y0),
            (self.x1, self.y1),
            (self.x0, self.y1),
        ];
        (0..4).any(|k| crossing(a, b, corners[k], corners[(k + 1) % 4]).is_some())
    }
}

/// A text as drawn: what it says and the box it covers.
#[derive(Debug, Clone)]
pub struct Label {
    pub text: String,
    pub at: Boxed,
}

/// A drawn line segment: its two ends and the index of the element it belongs to.
pub type Segment = ((f64, f64), (f64, f64), usize);

/// What a picture draws, as far as legibility goes.
#[derive(Debug, Default)]
pub struct Drawing {
    pub view: Option<Boxed>,
    pub labels: Vec<Label>,
    /// Line segments, each with the index of the element it belongs to.
    pub segments: Vec<Segment>,
    /// Opaque discs (centre, radius, element index): what they cover of lines drawn before
    /// them is not seen.
    pub discs: Vec<((f64, f64), f64, usize)>,
}

/// The width of a character as a share of the font size: Helvetica's widest common glyphs
/// (digits are 0.556, capitals up to 0.72, lower case about 0.5) rounded up, so that a box is
/// never smaller than the text.
const CHAR_WIDTH: f64 = 0.6;
/// Above and below the baseline, as shares of the font size (ascenders, descenders).
const ASCENT: f64 = 0.75;
const DESCENT: f64 = 0.22;

fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let mut rest = tag;
    while let Some(at) = rest.find(name) {
        let before = rest[..at].chars().last();
        let after = &rest[at + name.len()..];
        if before.is_some_and(char::is_whitespace) && after.starts_with("=\"") {
            let value = &after[2..];
            return value.find('"').map(|end| &value[..end]);
        }
        rest = after;
    }
    None
}

fn num(tag: &str, name: &str) -> Option<f64> {
    attr(tag, name).and_then(|v| v.trim().parse().ok())
}

fn numbers(text: &str) -> Vec<f64> {
    text.split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
        .filter(|s| !s.is_empty())
        .filter_map(|s| s.parse().ok())
        .collect()
}

fn unescape(text: &str) -> String {
    text.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&")
}

/// The box of a text of `chars` characters at `(x, y)` (its baseline), `size` high, anchored
/// as `anchor` says, turned by `rotate` degrees about `(cx, cy)` when given.
fn text_box(
    x: f64,
    y: f64,
    size: f64,
    chars: usize,
    anchor: &str,
    rotate: Option<(f64, f64, f64)>,
) -> Boxed {
    let w = chars as f64 * CHAR_WIDTH * size;
    let x0 = match anchor {
        "middle" => x - w / 2.0,
        "end" => x - w,
        _ => x,
    };
    let plain = Boxed {
        x0,
        y0: y - ASCENT * size,
        x1: x0 + w,
        y1: y + DESCENT * size,
    };
    let Some((angle, cx, cy)) = rotate else {
        return plain;
    };
    let (s, c) = angle.to_radians().sin_cos();
    let turn = |(px, py): (f64, f64)| {
        let (dx, dy) = (px - cx, py - cy);
        (cx + dx * c - dy * s, cy + dx * s + dy * c)
    };
    let corners = [
        turn((plain.x0, plain.y0)),
        turn((plain.x1, plain.y0)),
        turn((plain.x1, plain.y1)),
        turn((plain.x0, plain.y1)),
    ];
    let fold = |f: fn(f64, f64) -> f64, k: fn(&(f64, f64)) -> f64, start: f64| {
        corners.iter().map(k).fold(start, f)
    };
    Boxed {
        x0: fold(f64::min, |p| p.0, f64::INFINITY),
        y0: fold(f64::min, |p| p.1, f64::INFINITY),
        x1: fold(f64::max, |p| p.0, f64::NEG_INFINITY),
        y1: fold(f64::max, |p| p.1, f64::NEG_INFINITY),
    }
}

/// Reads what `svg` draws.
pub fn read(svg: &str) -> Drawing {
    let mut d = Drawing::default();
    let mut base_size = 16.0;
    let mut rest = svg;
    let mut element = 0;
    let mut in_defs = false;
    while let Some(open) = rest.find('<') {
        rest = &rest[open + 1..];
        let Some(close) = rest.find('>') else { break };
        let tag = &rest[..close];
        let name: String = tag
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '/')
            .collect();
        element += 1;
        match name.as_str() {
            "defs" => in_defs = true,
            "/defs" => in_defs = false,
            _ if in_defs => {}
            "svg" => {
                base_size = num(tag, "font-size").unwrap_or(base_size);
                if let Some(v) = attr(tag, "viewBox") {
                    let v = numbers(v);
                    d.view = Some(Boxed {
                        x0: v[0],
                        y0: v[1],
                        x1: v[0] + v[2],
                        y1: v[1] + v[3],
                    });
                }
            }
            "text" => {
                let after = &rest[close + 1..];
                let end = after.find("</text>").unwrap_or(0);
                let text = unescape(&after[..end]);
                let size = num(tag, "font-size").unwrap_or(base_size);
                let rotate = attr(tag, "transform")
                    .and_then(|t| t.strip_prefix("rotate("))
                    .map(numbers)
                    .map(|v| {
                        (
                            v[0],
                            v.get(1).copied().unwrap_or(0.0),
                            v.get(2).copied().unwrap_or(0.0),
                        )
                    });
                let at = text_box(
                    num(tag, "x").unwrap_or(0.0),
                    num(tag, "y").unwrap_or(0.0),
                    size,
                    text.chars().count(),
                    attr(tag, "text-anchor").unwrap_or("start"),
                    rotate,
                );
                d.labels.push(Label { text, at });
            }
            "circle" => {
                let opaque = attr(tag, "fill").is_some_and(|f| f != "none")
                    && attr(tag, "fill-opacity").is_none()
                    && attr(tag, "opacity").is_none();
                if opaque {
                    let c = (num(tag, "cx").unwrap_or(0.0), num(tag, "cy").unwrap_or(0.0));
                    d.discs.push((c, num(tag, "r").unwrap_or(0.0), element));
                }
            }
            "line" => {
                let p = |a, b| (num(tag, a).unwrap_or(0.0), num(tag, b).unwrap_or(0.0));
                d.segments.push((p("x1", "y1"), p("x2", "y2"), element));
            }
            "polyline" | "path" => {
                let points = if name == "polyline" {
                    numbers(attr(tag, "points").unwrap_or(""))
                } else {
                    // Only M and L commands (absolute): the pictures draw nothing else.
                    numbers(attr(tag, "d").unwrap_or(""))
                };
                let points: Vec<(f64, f64)> =
                    points.chunks_exact(2).map(|p| (p[0], p[1])).collect();
                for pair in points.windows(2) {
                    if pair[0] != pair[1] {
                        d.segments.push((pair[0], pair[1], element));
                    }
                }
            }
            _ => {}
        }
        rest = &rest[close + 1..];
    }
    d
}

/// Where segments `a`-`b` and `c`-`d` cross, strictly inside both.
pub fn crossing(a: (f64, f64), b: (f64, f64), c: (f64, f64), d: (f64, f64)) -> Option<(f64, f64)> {
    let (r, s) = ((b.0 - a.0, b.1 - a.1), (d.0 - c.0, d.1 - c.1));
    let denom = r.0 * s.1 - r.1 * s.0;
    if denom.abs() < 1e-12 {
        return None;
    }
    let (qp0, qp1) = (c.0 - a.0, c.1 - a.1);
    let t = (qp0 * s.1 - qp1 * s.0) / denom;
    let u = (qp0 * r.1 - qp1 * r.0) / denom;
    let inside = |v: f64| v > 1e-9 && v < 1.0 - 1e-9;
    (inside(t) && inside(u)).then_some((a.0 + t * r.0, a.1 + t * r.1))
}

/// Every point where two drawn segments of different elements cross and can be seen (not
/// under an opaque disc drawn after both).
pub fn crossings(d: &Drawing) -> Vec<(f64, f64)> {
    let hidden = |(x, y): (f64, f64), after: usize| {
        d.discs.iter().any(|&((cx, cy), r, element)| {
            element > after && (x - cx).powi(2) + (y - cy).powi(2) < r * r
        })
    };
    let mut found = Vec::new();
    for (i, &(a, b, ea)) in d.segments.iter().enumerate() {
        for &(c, e, eb) in &d.segments[i + 1..] {
            if ea != eb {
                found.extend(crossing(a, b, c, e).filter(|&p| !hidden(p, ea.max(eb))));
            }
        }
    }
    found
}

/// What keeps `svg` from being read: one line per fault, empty when it is legible.
pub fn faults(svg: &str) -> Vec<String> {
    let d = read(svg);
    let mut faults = Vec::new();
    let Some(view) = d.view else {
        return vec!["no viewBox".into()];
    };
    for l in &d.labels {
        if !l.at.within(&view) {
            faults.push(format!(
                "`{}` ({:?}) is not inside the viewBox {view:?}",
                l.text, l.at
            ));
        }
    }
    for (i, a) in d.labels.iter().enumerate() {
        for b in &d.labels[i + 1..] {
            if a.at.overlaps(&b.at) {
                faults.push(format!("`{}` and `{}` overlap", a.text, b.text));
            }
        }
    }
    for p in crossings(&d) {
        for l in &d.labels {
            if l.at.holds(p) {
                faults.push(format!(
                    "`{}` lies over a crossing of lines at {p:?}",
                    l.text
                ));
            }
        }
    }
    faults
}

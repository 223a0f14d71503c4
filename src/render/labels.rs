//! Placing text where it can be read: inside the picture, off every other text and node, off
//! every point where two lines cross, and off other lines where there is room. A text's box is
//! computed from its font size and its length with the same metrics the legibility test
//! (`tests/common/legible.rs`) assumes, so that what is placed clear here is judged clear there.

/// A character's width as a share of the font size: the widest common glyphs of Helvetica and
/// of the usual `sans-serif` fallbacks, rounded up so that a box is never smaller than its text.
pub const CHAR_WIDTH: f64 = 0.6;
/// Above and below the baseline, as shares of the font size.
pub const ASCENT: f64 = 0.75;
pub const DESCENT: f64 = 0.22;
/// The least gap between two placed texts.
const GAP: f64 = 2.0;

/// A point of the picture.
pub type Point = (f64, f64);

/// An axis-aligned box: left, top, right, bottom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

impl Bounds {
    /// The box `w` x `h` centred on `(cx, cy)`.
    pub fn centred((cx, cy): Point, w: f64, h: f64) -> Bounds {
        Bounds {
            x0: cx - w / 2.0,
            y0: cy - h / 2.0,
            x1: cx + w / 2.0,
            y1: cy + h / 2.0,
        }
    }

    /// The box of a text of `chars` characters drawn `size` high with its middle at `x`
    /// (`text-anchor="middle"`) and its baseline at `baseline`.
    pub fn of_text(x: f64, baseline: f64, size: f64, chars: usize) -> Bounds {
        let w = text_width(chars, size);
        Bounds {
            x0: x - w / 2.0,
            y0: baseline - ASCENT * size,
            x1: x + w / 2.0,
            y1: baseline + DESCENT * size,
        }
    }

    fn grown(&self, by: f64) -> Bounds {
        Bounds {
            x0: self.x0 - by,
            y0: self.y0 - by,
            x1: self.x1 + by,
            y1: self.y1 + by,
        }
    }

    fn overlaps(&self, o: &Bounds) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }

    fn holds(&self, (x, y): Point) -> bool {
        self.x0 <= x && x <= self.x1 && self.y0 <= y && y <= self.y1
    }

    fn within(&self, o: &Bounds) -> bool {
        self.x0 >= o.x0 && self.x1 <= o.x1 && self.y0 >= o.y0 && self.y1 <= o.y1
    }

    /// Whether the segment `a`-`b` passes through the box.
    fn meets(&self, a: Point, b: Point) -> bool {
        if self.holds(a) || self.holds(b) {
            return true;
        }
        let c = [
            (self.x0, self.y0),
            (self.x1, self.y0),
            (self.x1, self.y1),
            (self.x0, self.y1),
        ];
        (0..4).any(|k| crossing(a, b, c[k], c[(k + 1) % 4]).is_some())
    }
}

/// The width of a text of `chars` characters, `size` high.
pub fn text_width(chars: usize, size: f64) -> f64 {
    chars as f64 * CHAR_WIDTH * size
}

/// The baseline that puts the middle of a text `size` high at `cy`.
pub fn baseline_for(cy: f64, size: f64) -> f64 {
    cy + (ASCENT - DESCENT) / 2.0 * size
}

/// Where segments `a`-`b` and `c`-`d` cross, strictly inside both.
pub fn crossing(a: Point, b: Point, c: Point, d: Point) -> Option<Point> {
    let (r, s) = ((b.0 - a.0, b.1 - a.1), (d.0 - c.0, d.1 - c.1));
    let denom = r.0 * s.1 - r.1 * s.0;
    if denom.abs() < 1e-12 {
        return None;
    }
    let (qx, qy) = (c.0 - a.0, c.1 - a.1);
    let t = (qx * s.1 - qy * s.0) / denom;
    let u = (qx * r.1 - qy * r.0) / denom;
    let inside = |v: f64| v > 1e-9 && v < 1.0 - 1e-9;
    (inside(t) && inside(u)).then_some((a.0 + t * r.0, a.1 + t * r.1))
}

/// A drawn segment and the element it belongs to (a text may sit on its own element's line).
#[derive(Debug, Clone, Copy)]
pub struct Segment {
    pub a: Point,
    pub b: Point,
    pub owner: usize,
}

/// What is already on the picture, and the place for the next text.
#[derive(Debug)]
pub struct Placer {
    frame: Bounds,
    taken: Vec<Bounds>,
    segments: Vec<Segment>,
    crossings: Vec<Point>,
}

impl Placer {
    /// A picture framed by `frame` on which `segments` are drawn.
    pub fn new(frame: Bounds, segments: Vec<Segment>) -> Placer {
        let mut crossings = Vec::new();
        for (i, s) in segments.iter().enumerate() {
            for t in &segments[i + 1..] {
                if s.owner != t.owner {
                    crossings.extend(crossing(s.a, s.b, t.a, t.b));
                }
            }
        }
        Placer {
            frame,
            taken: Vec::new(),
            segments,
            crossings,
        }
    }

    /// Marks `b` as taken (a node, a text placed by hand).
    pub fn take(&mut self, b: Bounds) {
        self.taken.push(b);
    }

    /// Whether a text may go at `b`: inside the frame, off what is taken, off every crossing.
    pub fn fits(&self, b: &Bounds) -> bool {
        b.within(&self.frame)
            && !self.taken.iter().any(|t| t.grown(GAP).overlaps(b))
            && !self.crossings.iter().any(|&p| b.grown(GAP).holds(p))
    }

    /// Whether `b` meets no line but those of `owner`.
    fn off_other_lines(&self, b: &Bounds, owner: usize) -> bool {
        self.segments
            .iter()
            .filter(|s| s.owner != owner)
            .all(|s| !b.meets(s.a, s.b))
    }

    /// What keeps a text from going at `b`: outside the frame, each text or node it would
    /// cover, each crossing under it.
    fn conflicts(&self, b: &Bounds) -> usize {
        usize::from(!b.within(&self.frame))
            + self
                .taken
                .iter()
                .filter(|t| t.grown(GAP).overlaps(b))
                .count()
            + self
                .crossings
                .iter()
                .filter(|&&p| b.grown(GAP).holds(p))
                .count()
    }

    /// Takes the first of `candidates` that fits and meets no other element's line, else the
    /// first that fits, else (a picture too crowded for its text) the one with the fewest
    /// conflicts. `candidates` must not be empty.
    pub fn place(&mut self, candidates: &[Bounds], owner: usize) -> Bounds {
        let chosen = candidates
            .iter()
            .find(|b| self.fits(b) && self.off_other_lines(b, owner))
            .or_else(|| candidates.iter().find(|b| self.fits(b)))
            .or_else(|| candidates.iter().min_by_key(|b| self.conflicts(b)))
            .copied()
            .expect("candidates to place a text");
        self.taken.push(chosen);
        chosen
    }
}

/// `text` broken into lines of at most `chars` characters, at spaces.
pub fn wrap(text: &str, chars: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match lines.last_mut() {
            Some(line) if line.chars().count() + 1 + word.chars().count() <= chars => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_text_goes_where_nothing_is_and_off_a_crossing() {
        let frame = Bounds::centred((50.0, 50.0), 100.0, 100.0);
        // Two lines crossing at the middle.
        let segments = vec![
            Segment {
                a: (0.0, 0.0),
                b: (100.0, 100.0),
                owner: 0,
            },
            Segment {
                a: (0.0, 100.0),
                b: (100.0, 0.0),
                owner: 1,
            },
        ];
        let mut p = Placer::new(frame, segments);
        let over_crossing = Bounds::centred((50.0, 50.0), 20.0, 10.0);
        assert!(!p.fits(&over_crossing));
        // On line 0 away from the crossing: taken; the same place again no longer fits.
        let on_own = Bounds::centred((20.0, 20.0), 10.0, 6.0);
        assert_eq!(p.place(&[over_crossing, on_own], 0), on_own);
        assert!(!p.fits(&on_own));
        // Outside the frame never fits.
        assert!(!p.fits(&Bounds::centred((99.0, 50.0), 10.0, 6.0)));
    }

    #[test]
    fn wrapping_keeps_words_and_width() {
        let lines = wrap("one two three four five", 9);
        assert_eq!(lines, ["one two", "three", "four five"]);
    }
}

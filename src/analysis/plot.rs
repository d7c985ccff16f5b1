//! A minimal SVG line plot for frequency responses (|H| against f): several
//! curves with a legend, linear axes with round ticks, axis labels, shaded
//! x-bands (e.g. the thesis's resonance ranges) and vertical markers.

use std::fmt::Write;

#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    pub label: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// Dashed, e.g. for a reference next to a measured curve.
    pub dashed: bool,
}

/// A shaded range of x, labelled near the top (labels stacked, so that
/// overlapping bands stay readable).
#[derive(Clone, Debug, PartialEq)]
pub struct Band {
    pub label: String,
    pub from: f64,
    pub to: f64,
}

/// A dashed vertical line at `x`.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    pub label: String,
    pub x: f64,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub curves: Vec<Curve>,
    pub bands: Vec<Band>,
    pub markers: Vec<Marker>,
    /// Axis limits; from the curves' data when `None`.
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
}

const WIDTH: f64 = 760.0;
const HEIGHT: f64 = 480.0;
/// Plot area inside the margins (left, top, right, bottom); the legend sits right.
const AREA: (f64, f64, f64, f64) = (70.0, 40.0, 590.0, 420.0);
const COLOURS: [&str; 6] = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf"];

/// Text safe inside SVG elements and attributes.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// Five to ten ticks at 1, 2 or 5 × 10ⁿ covering `(lo, hi)`.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let raw = (hi - lo) / 8.0;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].iter().map(|m| m * magnitude).find(|s| *s >= raw).unwrap_or(10.0 * magnitude);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last).map(|i| i as f64 * step).collect()
}

/// The finite extent of `values`, widened when empty or flat.
fn extent<'a>(values: impl Iterator<Item = &'a f64>) -> (f64, f64) {
    let (lo, hi) = values.filter(|v| v.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(*v), hi.max(*v)));
    if lo < hi {
        (lo, hi)
    } else {
        let centre = if lo.is_finite() { lo } else { 0.0 };
        (centre - 1.0, centre + 1.0)
    }
}

impl Plot {
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Plot {
        Plot { title: title.into(), x_label: x_label.into(), y_label: y_label.into(), ..Plot::default() }
    }

    pub fn to_svg(&self) -> String {
        let (x0, x1) = self.x_range.unwrap_or_else(|| extent(self.curves.iter().flat_map(|c| &c.x)));
        let (y0, y1) = self.y_range.unwrap_or_else(|| {
            let (lo, hi) = extent(self.curves.iter().flat_map(|c| &c.y));
            (lo.min(0.0), hi * 1.05)
        });
        let (left, top, right, bottom) = AREA;
        let px = |x: f64| left + (x - x0) / (x1 - x0) * (right - left);
        let py = |y: f64| bottom - (y - y0) / (y1 - y0) * (bottom - top);
        let mut svg = String::new();
        let _ = write!(svg, r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" font-family="sans-serif" font-size="12">"#);
        let _ = write!(svg, r#"<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/><clipPath id="area"><rect x="{left}" y="{top}" width="{}" height="{}"/></clipPath>"#, right - left, bottom - top);
        let label_y = |i: usize| top + 12.0 * (i + 1) as f64;
        for (i, band) in self.bands.iter().enumerate() {
            let (a, b) = (px(band.from.max(x0)), px(band.to.min(x1)));
            let _ = write!(svg, r##"<rect x="{a:.1}" y="{top}" width="{:.1}" height="{}" fill="#999" fill-opacity="0.2"/><text x="{:.1}" y="{}" text-anchor="middle" font-size="10">{}</text>"##, (b - a).max(0.0), bottom - top, 0.5 * (a + b), label_y(i), escape(&band.label));
        }
        self.axes(&mut svg, (x0, x1), (y0, y1), &px, &py);
        for (i, marker) in self.markers.iter().enumerate() {
            let x = px(marker.x);
            let _ = write!(svg, r##"<line x1="{x:.1}" y1="{top}" x2="{x:.1}" y2="{bottom}" stroke="#555" stroke-dasharray="4 3"/><text x="{:.1}" y="{}" font-size="10">{}</text>"##, x + 3.0, label_y(self.bands.len() + i), escape(&marker.label));
        }
        for (i, curve) in self.curves.iter().enumerate() {
            let colour = COLOURS[i % COLOURS.len()];
            let dash = if curve.dashed { r#" stroke-dasharray="6 4""# } else { "" };
            // Non-finite samples break the line.
            let mut runs = vec![String::new()];
            for (x, y) in curve.x.iter().zip(&curve.y) {
                if x.is_finite() && y.is_finite() {
                    let _ = write!(runs.last_mut().expect("one run"), "{:.2},{:.2} ", px(*x), py(*y));
                } else if !runs.last().expect("one run").is_empty() {
                    runs.push(String::new());
                }
            }
            for points in runs.iter().filter(|r| !r.is_empty()) {
                let _ = write!(svg, r#"<polyline clip-path="url(#area)" fill="none" stroke="{colour}" stroke-width="1.5"{dash} points="{}"/>"#, points.trim_end());
            }
            let y = top + 10.0 + 18.0 * i as f64;
            let _ = write!(svg, r#"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="{colour}" stroke-width="2"{dash}/><text x="{}" y="{}">{}</text>"#, right + 15.0, right + 40.0, right + 45.0, y + 4.0, escape(&curve.label));
        }
        svg.push_str("</svg>\n");
        svg
    }

    /// Frame, ticks with grid lines, axis labels and title.
    fn axes(&self, svg: &mut String, (x0, x1): (f64, f64), (y0, y1): (f64, f64), px: &dyn Fn(f64) -> f64, py: &dyn Fn(f64) -> f64) {
        let (left, top, right, bottom) = AREA;
        for x in ticks(x0, x1) {
            let _ = write!(svg, r##"<line x1="{0:.1}" y1="{top}" x2="{0:.1}" y2="{bottom}" stroke="#ddd"/><text x="{0:.1}" y="{1}" text-anchor="middle">{2}</text>"##, px(x), bottom + 16.0, x);
        }
        for y in ticks(y0, y1) {
            let _ = write!(svg, r##"<line x1="{left}" y1="{0:.1}" x2="{right}" y2="{0:.1}" stroke="#ddd"/><text x="{1}" y="{2:.1}" text-anchor="end">{3}</text>"##, py(y), left - 6.0, py(y) + 4.0, y);
        }
        let _ = write!(svg, r#"<rect x="{left}" y="{top}" width="{}" height="{}" fill="none" stroke="black"/>"#, right - left, bottom - top);
        let _ = write!(svg, r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#, 0.5 * (left + right), bottom + 40.0, escape(&self.x_label));
        let _ = write!(svg, r#"<text transform="translate(18 {}) rotate(-90)" text-anchor="middle">{}</text>"#, 0.5 * (top + bottom), escape(&self.y_label));
        let _ = write!(svg, r#"<text x="{}" y="24" text-anchor="middle" font-size="15">{}</text>"#, 0.5 * (left + right), escape(&self.title));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        assert_eq!(ticks(0.0, 15.0), [0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0]);
        assert_eq!(ticks(0.3, 2.6), [0.5, 1.0, 1.5, 2.0, 2.5]);
    }

    #[test]
    fn svg_is_well_formed_with_curves_bands_markers_and_labels() {
        let x: Vec<f64> = (0..=150).map(|k| k as f64 * 0.1).collect();
        let mut plot = Plot::new("Seat-to-pelvis <rigid>", "frequency [Hz]", "|H| [-]");
        plot.curves.push(Curve { label: "FMU".into(), x: x.clone(), y: x.iter().map(|f| 1.0 / (1.0 + f)).collect(), dashed: false });
        plot.curves.push(Curve { label: "thesis & model".into(), x: x.clone(), y: x.iter().map(|f| if *f == 5.0 { f64::NAN } else { 0.5 }).collect(), dashed: true });
        plot.bands.push(Band { label: "volunteers".into(), from: 4.5, to: 9.0 });
        plot.markers.push(Marker { label: "MADYMO 8 Hz".into(), x: 8.0 });
        let svg = plot.to_svg();
        let mut reader = quick_xml::Reader::from_str(&svg);
        let mut elements = Vec::new();
        loop {
            match reader.read_event().expect("well-formed XML") {
                quick_xml::events::Event::Eof => break,
                quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e) => elements.push(String::from_utf8_lossy(e.name().as_ref()).into_owned()),
                _ => {}
            }
        }
        assert_eq!(elements.iter().filter(|e| *e == "polyline").count(), 3, "the NaN splits the second curve");
        for text in ["Seat-to-pelvis &lt;rigid&gt;", "frequency [Hz]", "thesis &amp; model", "volunteers", "MADYMO 8 Hz", ">14<", "stroke-dasharray=\"6 4\""] {
            assert!(svg.contains(text), "{text}");
        }
    }
}

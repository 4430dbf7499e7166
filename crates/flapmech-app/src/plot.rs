//! SVG figures (via plotters): x–y plots, histograms and mechanism drawings.

use std::path::Path;

use plotters::prelude::*;

use flapmech::error::FlapError;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    /// A polyline through the points in order.
    Line,
    /// A thick polyline (for the series the figure is about).
    ThickLine,
    /// A small filled circle at each point.
    Dots,
    /// A larger hollow square at each point (for highlighted designs).
    Squares,
}

/// One labelled data series.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text; empty for no legend entry.
    pub label: String,
    /// The points.
    pub points: Vec<(f64, f64)>,
    /// How to draw them.
    pub mark: Mark,
    /// Index into the figure palette.
    pub color: usize,
}

impl Series {
    /// A series with the given label, points, mark and palette colour.
    pub fn new(
        label: impl Into<String>,
        points: Vec<(f64, f64)>,
        mark: Mark,
        color: usize,
    ) -> Self {
        Self {
            label: label.into(),
            points,
            mark,
            color,
        }
    }
}

const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 114, 189),
    RGBColor(217, 83, 25),
    RGBColor(119, 172, 48),
    RGBColor(126, 47, 142),
    RGBColor(150, 150, 150),
    RGBColor(237, 177, 32),
];

fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

fn plot_err<E: std::fmt::Display>(e: E) -> FlapError {
    FlapError::Plot(e.to_string())
}

fn bounds(series: &[Series]) -> Option<((f64, f64), (f64, f64))> {
    let mut it = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.0.is_finite() && p.1.is_finite());
    let first = it.next()?;
    let (mut x0, mut x1, mut y0, mut y1) = (first.0, first.0, first.1, first.1);
    for p in it {
        x0 = x0.min(p.0);
        x1 = x1.max(p.0);
        y0 = y0.min(p.1);
        y1 = y1.max(p.1);
    }
    let pad = |a: f64, b: f64| {
        let w = (b - a).abs().max(1e-9 * (1.0 + a.abs()));
        (a - 0.05 * w, b + 0.05 * w)
    };
    Some((pad(x0, x1), pad(y0, y1)))
}

/// How an x–y figure chooses its axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Range {
    /// Every finite point inside the axes.
    Full,
    /// Axes from the bulk of the data (Tukey's far-out fences, three
    /// interquartile ranges past the quartiles, per axis), so that a few
    /// extreme samples cannot squeeze every other point into a strip. Points
    /// outside are drawn as triangles on the border and counted in the legend.
    Robust,
}

/// Draws an x–y figure with any number of series to an SVG file, every
/// point inside the axes.
pub fn xy_plot(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<(), FlapError> {
    xy_plot_with(path, title, x_label, y_label, series, Range::Full)
}

/// True when some series has a finite point to draw.
pub fn has_points(series: &[Series]) -> bool {
    bounds(series).is_some()
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    let h = q * (sorted.len() - 1) as f64;
    let (i, f) = (h.floor() as usize, h - h.floor());
    let j = (i + 1).min(sorted.len() - 1);
    sorted[i] + f * (sorted[j] - sorted[i])
}

/// The robust range of one coordinate: the extent of the values inside the
/// far-out fences (all values when the quartiles coincide).
fn fenced(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    let (q1, q3) = (quantile(&v, 0.25), quantile(&v, 0.75));
    let iqr = q3 - q1;
    let (lo, hi) = if iqr > 0.0 {
        (q1 - 3.0 * iqr, q3 + 3.0 * iqr)
    } else {
        (f64::NEG_INFINITY, f64::INFINITY)
    };
    let inside = v.iter().copied().filter(|x| *x >= lo && *x <= hi);
    let a = inside.clone().fold(f64::INFINITY, f64::min);
    let b = inside.fold(f64::NEG_INFINITY, f64::max);
    (a, b)
}

fn robust_bounds(series: &[Series]) -> Option<((f64, f64), (f64, f64))> {
    let pts: Vec<(f64, f64)> = series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    if pts.is_empty() {
        return None;
    }
    let (x0, x1) = fenced(pts.iter().map(|p| p.0).collect());
    let (y0, y1) = fenced(pts.iter().map(|p| p.1).collect());
    let pad = |a: f64, b: f64| {
        let w = (b - a).abs().max(1e-9 * (1.0 + a.abs()));
        (a - 0.05 * w, b + 0.05 * w)
    };
    Some((pad(x0, x1), pad(y0, y1)))
}

/// The legend glyph of a mark, so scatter series show their point symbol.
fn legend_glyph<DB: DrawingBackend>(
    mark: Mark,
    c: RGBColor,
) -> impl Fn((i32, i32)) -> DynElement<'static, DB, (i32, i32)> {
    move |(x, y)| match mark {
        Mark::Line => PathElement::new(vec![(x, y), (x + 16, y)], c.stroke_width(1)).into_dyn(),
        Mark::ThickLine => {
            PathElement::new(vec![(x, y), (x + 16, y)], c.stroke_width(3)).into_dyn()
        }
        Mark::Dots => Circle::new((x + 8, y), 3, c.filled()).into_dyn(),
        Mark::Squares => {
            Rectangle::new([(x + 3, y - 5), (x + 13, y + 5)], c.stroke_width(2)).into_dyn()
        }
    }
}

/// [`xy_plot`] with a choice of axes.
pub fn xy_plot_with(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    range: Range,
) -> Result<(), FlapError> {
    xy_plot_legend(
        path,
        title,
        x_label,
        y_label,
        series,
        range,
        Legend::UpperLeft,
    )
}

/// Which corner of an x–y figure holds the legend.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Legend {
    /// Upper left, the default of [`xy_plot`] and [`xy_plot_with`].
    UpperLeft,
    /// Upper right.
    UpperRight,
    /// Lower left.
    LowerLeft,
    /// Lower right.
    LowerRight,
}

/// [`xy_plot_with`] with the legend in `legend`'s corner (for figures whose
/// data fill the upper left).
pub fn xy_plot_legend(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    range: Range,
    legend: Legend,
) -> Result<(), FlapError> {
    let b = match range {
        Range::Full => bounds(series),
        Range::Robust => robust_bounds(series),
    };
    let ((x0, x1), (y0, y1)) =
        b.ok_or_else(|| FlapError::Plot(format!("{title}: no finite points")))?;
    let root = SVGBackend::new(path, (720, 480)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(plot_err)?;
    let mut any_label = false;
    let inside = |p: &(f64, f64)| p.0 >= x0 && p.0 <= x1 && p.1 >= y0 && p.1 <= y1;
    let mut clipped = Vec::new();
    for s in series {
        let c = color(s.color);
        let finite = s
            .points
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite());
        let pts: Vec<(f64, f64)> = match s.mark {
            // Lines keep their shape; the plotting area clips them.
            Mark::Line | Mark::ThickLine => finite.collect(),
            Mark::Dots | Mark::Squares => {
                let (a, b): (Vec<_>, Vec<_>) = finite.partition(inside);
                clipped.extend(
                    b.into_iter()
                        .map(|p| ((p.0.clamp(x0, x1), p.1.clamp(y0, y1)), c)),
                );
                a
            }
        };
        let anno = match s.mark {
            Mark::Line => chart
                .draw_series(LineSeries::new(pts, c.stroke_width(1)))
                .map_err(plot_err)?,
            Mark::ThickLine => chart
                .draw_series(LineSeries::new(pts, c.stroke_width(3)))
                .map_err(plot_err)?,
            Mark::Dots => chart
                .draw_series(pts.into_iter().map(|p| Circle::new(p, 3, c.filled())))
                .map_err(plot_err)?,
            Mark::Squares => chart
                .draw_series(pts.into_iter().map(|p| {
                    EmptyElement::at(p) + Rectangle::new([(-5, -5), (5, 5)], c.stroke_width(2))
                }))
                .map_err(plot_err)?,
        };
        if !s.label.is_empty() {
            any_label = true;
            anno.label(s.label.clone()).legend(legend_glyph(s.mark, c));
        }
    }
    if !clipped.is_empty() {
        let n = clipped.len();
        chart
            .draw_series(
                clipped
                    .into_iter()
                    .map(|(p, c)| TriangleMarker::new(p, 6, c.stroke_width(2))),
            )
            .map_err(plot_err)?
            .label(format!(
                "{n} point{} outside the axes, drawn on the border",
                if n == 1 { "" } else { "s" }
            ))
            .legend(|(x, y)| TriangleMarker::new((x + 8, y), 6, BLACK.stroke_width(2)));
        any_label = true;
    }
    if any_label {
        // Our x–y figures rise from lower left to upper right (lift against
        // power, torque against saving): the upper left is where data are
        // not, the default.
        chart
            .configure_series_labels()
            .position(match legend {
                Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
                Legend::UpperRight => SeriesLabelPosition::UpperRight,
                Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
                Legend::LowerRight => SeriesLabelPosition::LowerRight,
            })
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(plot_err)?;
    }
    root.present().map_err(plot_err)?;
    Ok(())
}

/// Draws a histogram of `values` with `bins` equal bins; `marker` draws a
/// labelled vertical reference line (e.g. a constraint limit). Counts are
/// on an integer axis.
pub fn histogram(
    path: &Path,
    title: &str,
    x_label: &str,
    values: &[f64],
    bins: usize,
    marker: Option<(f64, &str)>,
) -> Result<(), FlapError> {
    let label = marker.map(|m| m.1.to_string());
    let marker = marker.map(|m| m.0);
    let vals: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    if vals.is_empty() || bins == 0 {
        return Err(FlapError::Plot(format!("{title}: nothing to histogram")));
    }
    let mut lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
    let mut hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if let Some(m) = marker.filter(|m| m.is_finite()) {
        lo = lo.min(m);
        hi = hi.max(m);
    }
    if hi - lo < 1e-12 {
        lo -= 0.5;
        hi += 0.5;
    }
    let w = (hi - lo) / bins as f64;
    let mut counts = vec![0_u32; bins];
    for v in &vals {
        let k = (((v - lo) / w) as usize).min(bins - 1);
        counts[k] += 1;
    }
    let peak = counts.iter().copied().max().unwrap_or(1);
    let top = peak + 1 + peak / 10;
    let root = SVGBackend::new(path, (640, 400)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(lo..hi, 0_u32..top)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc("count")
        .y_labels((top as usize + 1).min(11))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(plot_err)?;
    chart
        .draw_series(counts.iter().enumerate().map(|(k, &n)| {
            let a = lo + k as f64 * w;
            Rectangle::new([(a, 0), (a + w, n)], color(0).mix(0.6).filled())
        }))
        .map_err(plot_err)?;
    if let Some(m) = marker.filter(|m| m.is_finite()) {
        let c = color(1);
        chart
            .draw_series(LineSeries::new(vec![(m, 0), (m, top)], c.stroke_width(2)))
            .map_err(plot_err)?
            .label(label.unwrap_or_default())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], c.stroke_width(2)));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(plot_err)?;
    }
    root.present().map_err(plot_err)?;
    Ok(())
}

/// One mechanism configuration to draw: node positions and the links between them.
#[derive(Debug, Clone)]
pub struct Drawing {
    /// Legend text.
    pub label: String,
    /// Node positions.
    pub nodes: Vec<(f64, f64)>,
    /// Links as pairs of indices into `nodes`.
    pub links: Vec<(usize, usize)>,
    /// Ground pivots, as indices into `nodes` (drawn with a ground symbol).
    pub grounds: Vec<usize>,
    /// Palette colour.
    pub color: usize,
}

/// Draws mechanisms with equal axis scales in `unit` (the axis labels say
/// it); `region` is an optional polygon (the box constraint) drawn grey.
pub fn mechanism_drawing(
    path: &Path,
    title: &str,
    unit: &str,
    drawings: &[Drawing],
    region: Option<&[(f64, f64)]>,
) -> Result<(), FlapError> {
    let mut all: Vec<Series> = drawings
        .iter()
        .map(|d| Series::new("", d.nodes.clone(), Mark::Dots, d.color))
        .collect();
    if let Some(r) = region {
        all.push(Series::new("", r.to_vec(), Mark::Line, 4));
    }
    let ((x0, x1), (y0, y1)) =
        bounds(&all).ok_or_else(|| FlapError::Plot(format!("{title}: no finite nodes")))?;
    // Equal scales: widen the shorter range.
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let (w, h) = (x1 - x0, y1 - y0);
    let (px, py) = (600.0, 600.0);
    let s = (w / px).max(h / py);
    let (x0, x1) = (cx - 0.5 * s * px, cx + 0.5 * s * px);
    let (y0, y1) = (cy - 0.5 * s * py, cy + 0.5 * s * py);
    let root = SVGBackend::new(path, (680, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
        .x_desc(format!("x ({unit})"))
        .y_desc(format!("y ({unit})"))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(plot_err)?;
    if let Some(r) = region {
        let mut ring = r.to_vec();
        if let Some(&first) = r.first() {
            ring.push(first);
        }
        chart
            .draw_series(LineSeries::new(ring, color(4).stroke_width(1)))
            .map_err(plot_err)?;
    }
    for d in drawings {
        let c = color(d.color);
        for &(a, b) in &d.links {
            if let (Some(&pa), Some(&pb)) = (d.nodes.get(a), d.nodes.get(b)) {
                chart
                    .draw_series(LineSeries::new(vec![pa, pb], c.stroke_width(3)))
                    .map_err(plot_err)?;
            }
        }
        let anno = chart
            .draw_series(d.nodes.iter().map(|&p| Circle::new(p, 4, c.filled())))
            .map_err(plot_err)?;
        if !d.label.is_empty() {
            anno.label(d.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], c.stroke_width(3))
            });
        }
    }
    // Ground symbols (a triangle on a hatched base) under every ground pivot.
    let grounds: Vec<(f64, f64)> = drawings
        .iter()
        .flat_map(|d| d.grounds.iter().filter_map(|&g| d.nodes.get(g).copied()))
        .collect();
    if !grounds.is_empty() {
        chart
            .draw_series(grounds.into_iter().map(|p| {
                let [t, b, h] = ground_paths();
                let s = BLACK.stroke_width(1);
                EmptyElement::at(p)
                    + PathElement::new(t, s)
                    + PathElement::new(b, s)
                    + PathElement::new(h, s)
            }))
            .map_err(plot_err)?
            .label("ground pivot")
            .legend(|(x, y)| {
                let [t, b, h] = ground_paths();
                let s = BLACK.stroke_width(1);
                EmptyElement::at((x + 8, y - 6))
                    + PathElement::new(t, s)
                    + PathElement::new(b, s)
                    + PathElement::new(h, s)
            });
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(plot_err)?;
    root.present().map_err(plot_err)?;
    Ok(())
}

/// A ground symbol in pixel offsets from the pivot: a triangle below it on
/// a base line with a zigzag of hatching.
fn ground_paths() -> [Vec<(i32, i32)>; 3] {
    let triangle = vec![(0, 0), (-7, 11), (7, 11), (0, 0)];
    let base = vec![(-11, 11), (11, 11)];
    let mut hatch = Vec::new();
    for k in 0..5 {
        let x = -10 + 5 * k;
        hatch.push((x, 11));
        hatch.push((x - 4, 16));
    }
    [triangle, base, hatch]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figures_are_written_and_contain_their_data() {
        let dir = std::env::temp_dir().join(format!("flapmech-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("xy.svg");
        let front: Vec<(f64, f64)> = (0..20).map(|i| (f64::from(i), f64::from(i * i))).collect();
        xy_plot(
            &p,
            "front",
            "P",
            "L",
            &[
                Series::new("pareto", front, Mark::Dots, 0),
                Series::new("baseline", vec![(3.0, 40.0)], Mark::Squares, 1),
            ],
        )
        .unwrap();
        let svg = std::fs::read_to_string(&p).unwrap();
        assert!(svg.contains("<svg") && svg.contains("pareto") && svg.contains("baseline"));
        // 20 points and the legend's dot swatch.
        assert_eq!(svg.matches("<circle").count(), 21);

        let h = dir.join("h.svg");
        histogram(
            &h,
            "hist",
            "x",
            &[1.0, 2.0, 2.0, 3.0, f64::NAN],
            3,
            Some((2.5, "limit")),
        )
        .unwrap();
        assert!(std::fs::read_to_string(&h).unwrap().contains("hist"));
        assert!(histogram(&h, "empty", "x", &[f64::NAN], 3, None).is_err());

        let m = dir.join("m.svg");
        mechanism_drawing(
            &m,
            "mech",
            "mm",
            &[Drawing {
                label: "four-bar".into(),
                nodes: vec![(0.0, 0.0), (1.0, 0.0), (2.0, 2.0), (3.0, 0.0)],
                links: vec![(0, 1), (1, 2), (2, 3)],
                grounds: vec![0, 3],
                color: 0,
            }],
            Some(&[(-1.0, -1.0), (4.0, -1.0), (4.0, 3.0), (-1.0, 3.0)]),
        )
        .unwrap();
        let svg = std::fs::read_to_string(&m).unwrap();
        assert!(svg.contains("four-bar"));
        // Axis labels with the unit, and a labelled ground symbol.
        assert!(
            svg.contains("x (mm)") && svg.contains("y (mm)"),
            "axis labels"
        );
        assert!(svg.contains("ground pivot"));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn histograms_label_their_marker_and_count_in_integers() {
        let dir = std::env::temp_dir().join(format!("flapmech-hist-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let h = dir.join("h.svg");
        histogram(
            &h,
            "hist",
            "FTI",
            &[0.7, 0.71, 0.8],
            5,
            Some((0.65, "FTI_min")),
        )
        .unwrap();
        let svg = std::fs::read_to_string(&h).unwrap();
        assert!(svg.contains("FTI_min"), "marker label");
        // Tick labels of the count axis are whole numbers.
        let texts: Vec<&str> = svg
            .split("<text")
            .skip(1)
            .filter_map(|t| t.split('>').nth(1))
            .filter_map(|t| t.split('<').next())
            .map(str::trim)
            .collect();
        assert!(texts.contains(&"1") && texts.contains(&"2"), "{texts:?}");
        assert!(
            !texts.contains(&"0.5") && !texts.contains(&"1.5"),
            "{texts:?}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn robust_axes_clip_outliers_and_say_so() {
        let dir = std::env::temp_dir().join(format!("flapmech-robust-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut pts: Vec<(f64, f64)> = (0..40)
            .map(|i| (f64::from(i % 7), f64::from(i % 5)))
            .collect();
        pts.push((673.0, 2.0));
        let s = [Series::new("samples", pts.clone(), Mark::Dots, 0)];
        let ((x0, x1), _) = robust_bounds(&s).unwrap();
        assert!(x1 < 10.0 && x0 > -1.0, "robust x range {x0}..{x1}");
        let ((_, fx1), _) = bounds(&s).unwrap();
        assert!(fx1 > 600.0);
        let p = dir.join("r.svg");
        xy_plot_with(&p, "robust", "x", "y", &s, Range::Robust).unwrap();
        let svg = std::fs::read_to_string(&p).unwrap();
        assert!(
            svg.contains("1 point outside the axes"),
            "clipped count in legend"
        );
        // 40 points inside as circles, plus the legend swatch of the series.
        assert_eq!(svg.matches("<circle").count(), 41);
        let _ = std::fs::remove_dir_all(&dir);
    }
}

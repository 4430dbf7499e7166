//! SVG figures (via plotters): x–y plots, histograms and mechanism drawings.

use std::path::Path;

use plotters::prelude::*;

use crate::error::FlapError;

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

/// Draws an x–y figure with any number of series to an SVG file.
pub fn xy_plot(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<(), FlapError> {
    let ((x0, x1), (y0, y1)) =
        bounds(series).ok_or_else(|| FlapError::Plot(format!("{title}: no finite points")))?;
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
    for s in series {
        let c = color(s.color);
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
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
            anno.label(s.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], c.stroke_width(3))
            });
        }
    }
    if any_label {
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

/// Draws a histogram of `values` with `bins` equal bins; `marker` draws a
/// vertical reference line (e.g. a constraint limit).
pub fn histogram(
    path: &Path,
    title: &str,
    x_label: &str,
    values: &[f64],
    bins: usize,
    marker: Option<f64>,
) -> Result<(), FlapError> {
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
    let top = f64::from(counts.iter().copied().max().unwrap_or(1)) * 1.1;
    let root = SVGBackend::new(path, (640, 400)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(lo..hi, 0.0..top)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc("count")
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(plot_err)?;
    chart
        .draw_series(counts.iter().enumerate().map(|(k, &n)| {
            let a = lo + k as f64 * w;
            Rectangle::new(
                [(a, 0.0), (a + w, f64::from(n))],
                color(0).mix(0.6).filled(),
            )
        }))
        .map_err(plot_err)?;
    if let Some(m) = marker.filter(|m| m.is_finite()) {
        chart
            .draw_series(LineSeries::new(
                vec![(m, 0.0), (m, top)],
                color(1).stroke_width(2),
            ))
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
    /// Palette colour.
    pub color: usize,
}

/// Draws mechanisms with equal axis scales; `region` is an optional polygon
/// (the box constraint) drawn dashed-grey.
pub fn mechanism_drawing(
    path: &Path,
    title: &str,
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
        .x_label_area_size(30)
        .y_label_area_size(40)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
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
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(plot_err)?;
    root.present().map_err(plot_err)?;
    Ok(())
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
        assert_eq!(svg.matches("<circle").count(), 20);

        let h = dir.join("h.svg");
        histogram(
            &h,
            "hist",
            "x",
            &[1.0, 2.0, 2.0, 3.0, f64::NAN],
            3,
            Some(2.5),
        )
        .unwrap();
        assert!(std::fs::read_to_string(&h).unwrap().contains("hist"));
        assert!(histogram(&h, "empty", "x", &[f64::NAN], 3, None).is_err());

        let m = dir.join("m.svg");
        mechanism_drawing(
            &m,
            "mech",
            &[Drawing {
                label: "four-bar".into(),
                nodes: vec![(0.0, 0.0), (1.0, 0.0), (2.0, 2.0), (3.0, 0.0)],
                links: vec![(0, 1), (1, 2), (2, 3)],
                color: 0,
            }],
            Some(&[(-1.0, -1.0), (4.0, -1.0), (4.0, 3.0), (-1.0, 3.0)]),
        )
        .unwrap();
        assert!(std::fs::read_to_string(&m).unwrap().contains("four-bar"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}

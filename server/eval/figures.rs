//! The report's figures, as SVG (plotters): tracking of x, y, z, reference against end effector,
//! controllers side by side (like the paper's Figs. 7, 9, 11); the commanded joint speeds, one
//! panel per controller (Figs. 6, 8, 10); and a policy's learning curve (Fig. 4), which
//! `train` draws with the same function.

use std::path::Path;

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::series::Series;

/// A figure that could not be drawn or read.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    #[error("cannot draw {path}: {message}")]
    Draw { path: String, message: String },
    #[error("learning curve {origin}:{line}: {message}")]
    Curve {
        origin: String,
        line: usize,
        message: String,
    },
}

/// One training episode of a learning curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvePoint {
    pub episode: usize,
    /// J_n (39) of the episode (may be NaN for an episode that failed).
    pub j_n: f64,
    pub collisions: usize,
    /// Training wall time when the episode ended (s).
    pub wall_s: f64,
}

/// Header of `learning_curve.csv`.
pub const CURVE_HEADER: &str = "episode,J_n,collisions,wall_s";

impl CurvePoint {
    /// One line of `learning_curve.csv`.
    pub fn csv_line(&self) -> String {
        format!("{},{},{},{:.3}", self.episode, self.j_n, self.collisions, self.wall_s)
    }
}

/// Reads a `learning_curve.csv` (as `train` writes it).
pub fn parse_curve(text: &str, origin: &str) -> Result<Vec<CurvePoint>, FigureError> {
    let fail = |line: usize, message: String| FigureError::Curve {
        origin: origin.to_owned(),
        line,
        message,
    };
    let mut lines = text.lines().enumerate();
    match lines.next() {
        Some((_, header)) if header.trim() == CURVE_HEADER => {}
        _ => return Err(fail(1, format!("header must be `{CURVE_HEADER}`"))),
    }
    let mut points = Vec::new();
    for (number, line) in lines.filter(|(_, l)| !l.trim().is_empty()) {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let bad = || fail(number + 1, format!("expected {CURVE_HEADER}, found `{line}`"));
        if fields.len() != 4 {
            return Err(bad());
        }
        points.push(CurvePoint {
            episode: fields[0].parse().map_err(|_| bad())?,
            j_n: fields[1].parse().map_err(|_| bad())?,
            collisions: fields[2].parse().map_err(|_| bad())?,
            wall_s: fields[3].parse().map_err(|_| bad())?,
        });
    }
    Ok(points)
}

/// Colours of the controllers' lines, in plan order, and of the six joints.
const PALETTE: [RGBColor; 6] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

fn draw_error(path: &Path) -> impl Fn(&dyn std::fmt::Display) -> FigureError + '_ {
    move |e| FigureError::Draw {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// Lowest and highest of `values`, widened by 5 % (and to at least `min_span`).
fn range(values: impl Iterator<Item = f64>, min_span: f64) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if !lo.is_finite() {
        return (-min_span / 2.0, min_span / 2.0);
    }
    let pad = ((hi - lo).max(min_span) - (hi - lo)) / 2.0 + (hi - lo).max(min_span) * 0.05;
    (lo - pad, hi + pad)
}

fn duration(series: &[&Series]) -> f64 {
    series
        .iter()
        .filter_map(|s| s.samples.last().map(|x| x.t))
        .fold(1.0, f64::max)
}

/// Tracking of the first trace of `set`: rows x, y, z; one column per controller; p_d in black,
/// p_e in the controller's colour. Every panel of a row shares its axis range.
pub fn tracking(path: &Path, set: &str, series: &[&Series]) -> Result<(), FigureError> {
    let fail = draw_error(path);
    let columns = series.len().max(1);
    let root = SVGBackend::new(path, (420 * columns as u32, 720)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let root = root
        .titled(
            &format!("End-effector position p_e against reference p_d, {set}"),
            ("sans-serif", 20),
        )
        .map_err(|e| fail(&e))?;
    let panels = root.split_evenly((3, columns));
    let end = duration(series);
    for (axis, name) in ["x", "y", "z"].iter().enumerate() {
        let (lo, hi) = range(
            series
                .iter()
                .flat_map(|s| s.samples.iter().flat_map(move |x| [x.p_d[axis], x.p_e[axis]])),
            0.1,
        );
        for (column, s) in series.iter().enumerate() {
            let area = &panels[axis * columns + column];
            let title = format!("{} — {name}", s.controller);
            let mut chart = time_panel(area, &title, end, (lo, hi), &format!("{name} (m)"), 2).map_err(|e| fail(&e))?;
            let colour = PALETTE[column % PALETTE.len()];
            chart
                .draw_series(LineSeries::new(s.samples.iter().map(|x| (x.t, x.p_d[axis])), BLACK))
                .map_err(|e| fail(&e))?
                .label("p_d")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK));
            chart
                .draw_series(LineSeries::new(
                    s.samples.iter().map(|x| (x.t, x.p_e[axis])),
                    colour.stroke_width(2),
                ))
                .map_err(|e| fail(&e))?
                .label("p_e")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(2)));
            legend(&mut chart).map_err(|e| fail(&e))?;
        }
    }
    root.present().map_err(|e| fail(&e))
}

/// The commanded joint speeds q̇_d of the first trace of `set`, one panel per controller (rows),
/// all on one axis range.
pub fn joint_speeds(path: &Path, set: &str, series: &[&Series]) -> Result<(), FigureError> {
    let fail = draw_error(path);
    let rows = series.len().max(1);
    let root = SVGBackend::new(path, (900, 260 * rows as u32 + 40)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let root = root
        .titled(&format!("Commanded joint speeds q̇_d, {set}"), ("sans-serif", 20))
        .map_err(|e| fail(&e))?;
    let panels = root.split_evenly((rows, 1));
    let end = duration(series);
    let (lo, hi) = range(
        series
            .iter()
            .flat_map(|s| s.samples.iter().flat_map(|x| x.qd.iter().copied())),
        0.2,
    );
    for (s, area) in series.iter().zip(panels.iter()) {
        let mut chart =
            time_panel(area, &s.controller.to_string(), end, (lo, hi), "q̇_d (rad/s)", 1).map_err(|e| fail(&e))?;
        for (joint, &colour) in PALETTE.iter().enumerate() {
            chart
                .draw_series(LineSeries::new(s.samples.iter().map(|x| (x.t, x.qd[joint])), colour))
                .map_err(|e| fail(&e))?
                .label(format!("joint {}", joint + 1))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour));
        }
        legend(&mut chart).map_err(|e| fail(&e))?;
    }
    root.present().map_err(|e| fail(&e))
}

/// A chart with two linear f64 axes.
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// One panel over time 0..`end` s: caption, light grid, axis names, `decimals` on the y labels.
fn time_panel<'a, DB: DrawingBackend + 'a>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
    end: f64,
    (lo, hi): (f64, f64),
    y_desc: &str,
    decimals: usize,
) -> Result<Chart<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 15))
        .margin(8)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..end, lo..hi)?;
    chart
        .configure_mesh()
        .light_line_style(WHITE)
        .bold_line_style(RGBColor(225, 225, 225))
        .x_desc("t (s)")
        .y_desc(y_desc)
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.decimals$}"))
        .draw()?;
    Ok(chart)
}

fn legend<'a, DB: DrawingBackend + 'a>(chart: &mut Chart<'a, DB>) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.3))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
}

/// The learning curve, like the paper's Fig. 4: J_n per episode and its 20-episode moving
/// average; the axis follows the average (single early episodes can be far lower).
pub fn learning_curve(path: &Path, curve: &[CurvePoint]) -> Result<(), FigureError> {
    let fail = draw_error(path);
    let window = 20;
    let average: Vec<(f64, f64)> = (0..curve.len())
        .map(|i| {
            let finite: Vec<f64> = curve[i.saturating_sub(window - 1)..=i]
                .iter()
                .map(|r| r.j_n)
                .filter(|s| s.is_finite())
                .collect();
            (
                curve[i].episode as f64,
                finite.iter().sum::<f64>() / finite.len().max(1) as f64,
            )
        })
        .collect();
    let lowest = average
        .iter()
        .map(|(_, v)| *v)
        .filter(|v| v.is_finite())
        .fold(-1.0f64, f64::min)
        * 1.1;
    let episodes = curve.last().map_or(1, |p| p.episode + 1) as f64;
    let root = SVGBackend::new(path, (800, 450)).into_drawing_area();
    draw_curve(&root, curve, &average, lowest, episodes).map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))
}

fn draw_curve<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    curve: &[CurvePoint],
    average: &[(f64, f64)],
    lowest: f64,
    episodes: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(root)
        .caption(
            "NAF learning curve: J_n per episode, 20-episode average",
            ("sans-serif", 20),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(0f64..episodes, lowest..0.0)?;
    chart
        .configure_mesh()
        .light_line_style(WHITE)
        .bold_line_style(RGBColor(225, 225, 225))
        .x_desc("episode")
        .y_desc("J_n")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .draw()?;
    let points = curve
        .iter()
        .filter(|r| r.j_n.is_finite() && r.j_n >= lowest)
        .map(|r| (r.episode as f64, r.j_n));
    chart.draw_series(LineSeries::new(points, RGBColor(230, 150, 150)))?;
    chart.draw_series(LineSeries::new(average.iter().copied(), RED.stroke_width(2)))?;
    Ok(())
}

/// ROC curves of the out-of-distribution monitor (`bench ood`): one per kind of positive state,
/// its AUROC in the legend, the point at the monitor's `threshold` marked on each.
pub fn roc(path: &Path, curves: &[(String, f64, &[super::roc::RocPoint])], threshold: f64) -> Result<(), FigureError> {
    let fail = draw_error(path);
    let root = SVGBackend::new(path, (640, 600)).into_drawing_area();
    draw_roc(&root, curves, threshold).map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))
}

fn draw_roc<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    curves: &[(String, f64, &[super::roc::RocPoint])],
    threshold: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(root)
        .caption("Out-of-distribution score against set 1 states", ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(0f64..1.0, 0f64..1.0)?;
    chart
        .configure_mesh()
        .light_line_style(WHITE)
        .bold_line_style(RGBColor(225, 225, 225))
        .x_desc("false positive rate (set 1 states flagged)")
        .y_desc("true positive rate")
        .label_style(("sans-serif", 14))
        .draw()?;
    chart.draw_series(LineSeries::new([(0.0, 0.0), (1.0, 1.0)], BLACK.mix(0.3)))?;
    for (k, (name, auroc, curve)) in curves.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        chart
            .draw_series(LineSeries::new(
                curve.iter().map(|p| (p.false_positive_rate, p.true_positive_rate)),
                colour.stroke_width(2),
            ))?
            .label(format!("{name} (AUROC {auroc:.3})"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(2)));
        let marked = curve.iter().min_by(|a, b| {
            (a.threshold - threshold)
                .abs()
                .total_cmp(&(b.threshold - threshold).abs())
        });
        chart.draw_series(
            marked.map(|p| Circle::new((p.false_positive_rate, p.true_positive_rate), 5, colour.filled())),
        )?;
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.3))
        .position(SeriesLabelPosition::LowerRight)
        .draw()
}

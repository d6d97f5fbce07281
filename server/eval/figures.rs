//! The report's figures, as SVG (plotters), printable as they are at a paper's 7 in width
//! ([`WIDTH`]; no text under 8 pt; legends above the panels, off the data; subscripts; each
//! controller in its colour): tracking of x, y, z, every controller's end effector over the
//! reference in one panel per axis (the paper's Fig. 7; also 9, 11); the commanded joint speeds,
//! one panel per controller, each on its own range (Figs. 6, 8, 10); and the learning curves
//! (Fig. 4), which `train` draws with the same function. [`super::export`] makes PDF and PNG
//! copies. One file (≈ 680 lines) because every figure is a few calls on the same layout
//! helpers (title and legend strip, time panels, colours): split by figure, each file would
//! import them all and hold little else.

use std::path::Path;

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::export;
use super::series::Series;
use crate::control::lane_colours;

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

/// Figure width (px of the SVG): printed 7 in wide, as a two-column paper's full width, at
/// [`PX_PER_INCH`].
pub const WIDTH: u32 = 720;
pub const PX_PER_INCH: f32 = WIDTH as f32 / 7.0;
/// Text sizes as plotters takes them; its SVG backend writes `font-size` 1/1.24 of them
/// (px). At 7 in: [`TEXT_PX`] prints at 8.4 pt (ticks, axis names, legends), [`CAPTION_PX`] at
/// 9.5 pt (panel captions), [`TITLE_PX`] at 11.3 pt.
pub const TEXT_PX: u32 = 15;
pub const CAPTION_PX: u32 = 17;
pub const TITLE_PX: u32 = 20;

/// Colours of the six joints (the recordings' and the console's).
const JOINT_COLOURS: [RGBColor; 6] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// The table top's line in the tracking figures: the brown of a wooden table, apart from every
/// controller's colour.
const TABLE_COLOUR: RGBColor = RGBColor(140, 98, 57);

/// Colours of learning curves and ROC curves, in order.
const CURVE_COLOURS: [RGBColor; 4] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

/// The joints' names in legends: q̇₁ (shoulder pan) … q̇₆ (wrist 3).
const JOINT_NAMES: [&str; 6] = [
    "q̇₁ shoulder pan",
    "q̇₂ shoulder lift",
    "q̇₃ elbow",
    "q̇₄ wrist 1",
    "q̇₅ wrist 2",
    "q̇₆ wrist 3",
];

/// Each contender's line colour: its controller's, shaded for a controller's second contender
/// (`mpc` and `mpc+shield`), as in the console and the recordings.
fn contender_colours(series: &[&Series]) -> Vec<RGBColor> {
    let kinds: Vec<_> = series.iter().map(|s| s.controller.controller).collect();
    lane_colours(&kinds)
        .into_iter()
        .map(|c| RGBColor(c.0[0], c.0[1], c.0[2]))
        .collect()
}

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

/// `colour` at 35 % on white, opaque (PDF viewers and printers handle it as drawn).
fn light(colour: RGBColor) -> RGBColor {
    let mix = |c: u8| (255.0 - (255.0 - f64::from(c)) * 0.35).round() as u8;
    RGBColor(mix(colour.0), mix(colour.1), mix(colour.2))
}

/// How a legend entry's line is drawn.
#[derive(Debug, Clone, Copy)]
enum Stroke {
    Solid(u32),
    Dashed,
    /// A filled band (stretches of time), sampled as a block.
    Band,
}

/// Text widths as the SVG backend estimates them run short of DejaVu Sans as set: widened by
/// this, a legend row does not run off the figure.
const TEXT_WIDTH_MARGIN: f64 = 1.2;

/// Height of one row of a legend strip (px).
const LEGEND_ROW_PX: u32 = 20;

/// A legend's rows: each its entries' indices, with their widths (px).
type LegendRows = Vec<Vec<(usize, i32)>>;

/// Legend entries laid out in rows across `width` px: each row's entries, with their widths.
fn legend_rows<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, RGBColor, Stroke)],
    width: u32,
) -> Result<LegendRows, DrawingAreaErrorKind<DB::ErrorType>> {
    let font = ("sans-serif", TEXT_PX).into_font().color(&BLACK);
    let mut rows: LegendRows = vec![Vec::new()];
    let mut used = 0;
    for (i, (label, _, _)) in entries.iter().enumerate() {
        let (w, _) = area.estimate_text_size(label, &font)?;
        let w = LEGEND_SAMPLE_PX + 6 + (f64::from(w) * TEXT_WIDTH_MARGIN) as i32;
        let last = rows.len() - 1;
        if !rows[last].is_empty() && used + LEGEND_GAP_PX + w > width as i32 - 8 {
            rows.push(Vec::new());
            used = 0;
        }
        let row = rows.len() - 1;
        used += if rows[row].is_empty() { w } else { LEGEND_GAP_PX + w };
        rows[row].push((i, w));
    }
    Ok(rows)
}

/// Length of a legend entry's line sample and the gap between entries (px).
const LEGEND_SAMPLE_PX: i32 = 22;
const LEGEND_GAP_PX: i32 = 18;

/// The legend entries (a line sample, then its label) in centred rows across `area`, above
/// the panels rather than over the data.
fn legend_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, RGBColor, Stroke)],
    rows: &[Vec<(usize, i32)>],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (width, _) = area.dim_in_pixel();
    let font = ("sans-serif", TEXT_PX).into_font().color(&BLACK);
    for (r, row) in rows.iter().enumerate() {
        let total: i32 = row.iter().map(|(_, w)| w).sum::<i32>() + LEGEND_GAP_PX * (row.len() as i32 - 1).max(0);
        let mut x = ((width as i32 - total) / 2).max(4);
        let y = (r as u32 * LEGEND_ROW_PX + LEGEND_ROW_PX / 2 + 3) as i32;
        for &(i, w) in row {
            let (label, colour, stroke) = &entries[i];
            let sample = LEGEND_SAMPLE_PX;
            match stroke {
                Stroke::Solid(px) => area.draw(&PathElement::new(
                    vec![(x, y), (x + sample, y)],
                    colour.stroke_width(*px),
                ))?,
                Stroke::Dashed => {
                    for dash in [0, 9, 18] {
                        area.draw(&PathElement::new(
                            vec![(x + dash, y), (x + (dash + 5).min(sample), y)],
                            colour.stroke_width(1),
                        ))?;
                    }
                }
                Stroke::Band => area.draw(&Rectangle::new([(x, y - 6), (x + sample, y + 6)], colour.filled()))?,
            }
            area.draw(&Text::new(
                label.clone(),
                (x + sample + 6, y - TEXT_PX as i32 / 2),
                font.clone(),
            ))?;
            x += w + LEGEND_GAP_PX;
        }
    }
    Ok(())
}

/// Splits off a figure's title and its legend strip; returns the area left for the panels.
fn head<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    entries: &[(String, RGBColor, Stroke)],
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", TITLE_PX))?;
    let rows = legend_rows(&root, entries, root.dim_in_pixel().0)?;
    let (strip, panels) = root.split_vertically(rows.len() as u32 * LEGEND_ROW_PX + 6);
    legend_strip(&strip, entries, &rows)?;
    Ok(panels)
}

/// Whether series `i` traces the p_e of an earlier one to within a micrometre at every sample
/// (a hybrid whose policy never handed over, beside its DRL): drawn dashed over it, so that
/// both lines show.
fn retraces(series: &[&Series], i: usize) -> bool {
    let own = &series[i].samples;
    series[..i].iter().any(|other| {
        other.samples.len() == own.len()
            && other
                .samples
                .iter()
                .zip(own)
                .all(|(a, b)| (a.p_e - b.p_e).norm() < 1e-6)
    })
}

/// Where each hybrid among `series` had handed over to the MPC: its stretches of time (s).
fn hand_overs(series: &Series) -> Vec<(f64, f64)> {
    let mut stretches = Vec::new();
    let mut start = None;
    let mut last_t = 0.0;
    for x in &series.samples {
        match (x.mpc_in_charge, start) {
            (true, None) => start = Some(x.t),
            (false, Some(t0)) => {
                stretches.push((t0, x.t));
                start = None;
            }
            _ => {}
        }
        last_t = x.t;
    }
    if let Some(t0) = start {
        stretches.push((t0, last_t));
    }
    stretches
}

/// Tracking of the first trace of `set`, as the paper's Fig. 7: one panel per axis, the
/// reference p_d (dashed) and every controller's p_e in its colour over it (dashed where it
/// retraces an earlier controller's). Marked too: the table top (`table_height_m`) in the z
/// panel, which no tool goes below however low the reference, and, shaded in the MPC's colour,
/// the stretches where a hybrid had handed over to the MPC.
pub fn tracking(path: &Path, set: &str, series: &[&Series], table_height_m: Option<f64>) -> Result<(), FigureError> {
    let fail = draw_error(path);
    let colours = contender_colours(series);
    let dashed: Vec<bool> = (0..series.len()).map(|i| retraces(series, i)).collect();
    let mpc_colour = {
        let [r, g, b] = crate::control::ControllerKind::Mpc.colour().0;
        light(RGBColor(r, g, b))
    };
    let handed: Vec<Vec<(f64, f64)>> = series.iter().map(|s| hand_overs(s)).collect();
    let mut entries = vec![("p_d (reference)".to_owned(), BLACK, Stroke::Dashed)];
    entries.extend(series.iter().zip(&colours).zip(&dashed).map(|((s, c), &d)| {
        let label = format!("{} p_e", s.controller.label());
        if d {
            (format!("{label} (= an earlier line)"), *c, Stroke::Dashed)
        } else {
            (label, *c, Stroke::Solid(2))
        }
    }));
    for (s, stretches) in series.iter().zip(&handed) {
        if !stretches.is_empty() {
            entries.push((
                format!("MPC in charge of {}", s.controller.label()),
                mpc_colour,
                Stroke::Band,
            ));
        }
    }
    if table_height_m.is_some() {
        entries.push(("table top".to_owned(), TABLE_COLOUR, Stroke::Solid(2)));
    }
    let root = SVGBackend::new(path, (WIDTH, 3 * 190 + 70)).into_drawing_area();
    let panels = head(
        &root,
        &format!("End-effector position p_e against the reference p_d, {set}"),
        &entries,
    )
    .map_err(|e| fail(&e))?;
    let panels = panels.split_evenly((3, 1));
    let end = duration(series);
    // The reference is the same for every controller: drawn once, from the first.
    let reference = series.first();
    for (axis, name) in ["x", "y", "z"].iter().enumerate() {
        let table = table_height_m.filter(|_| axis == 2);
        let (lo, hi) = range(
            series
                .iter()
                .flat_map(|s| s.samples.iter().flat_map(move |x| [x.p_d[axis], x.p_e[axis]]))
                .chain(table),
            0.1,
        );
        let mut chart = time_panel(&panels[axis], None, end, (lo, hi), &format!("{name} (m)"), 2, axis == 2)
            .map_err(|e| fail(&e))?;
        // Under the lines: the hand-overs' stretches, then the table top.
        for &(t0, t1) in handed.iter().flatten() {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(t0, lo), (t1, hi)],
                    mpc_colour.filled(),
                )))
                .map_err(|e| fail(&e))?;
        }
        if let Some(z) = table {
            chart
                .draw_series(LineSeries::new([(0.0, z), (end, z)], TABLE_COLOUR.stroke_width(2)))
                .map_err(|e| fail(&e))?;
        }
        for ((s, colour), &retraced) in series.iter().zip(&colours).zip(&dashed) {
            let points = s.samples.iter().map(|x| (x.t, x.p_e[axis]));
            if retraced {
                chart
                    .draw_series(DashedLineSeries::new(points, 8, 8, colour.stroke_width(2)))
                    .map_err(|e| fail(&e))?;
            } else {
                chart
                    .draw_series(LineSeries::new(points, colour.stroke_width(2)))
                    .map_err(|e| fail(&e))?;
            }
        }
        // On top: a controller that tracks it closely would hide it.
        if let Some(s) = reference {
            chart
                .draw_series(DashedLineSeries::new(
                    s.samples.iter().map(|x| (x.t, x.p_d[axis])),
                    5,
                    4,
                    BLACK.stroke_width(1),
                ))
                .map_err(|e| fail(&e))?;
        }
    }
    root.present().map_err(|e| fail(&e))?;
    drop(root);
    export::subscripts_in(path)
}

/// The commanded joint speeds q̇_d of the first trace of `set`, one panel per controller (rows),
/// each on its own range: `direct`'s fast start would flatten the others to a line.
pub fn joint_speeds(path: &Path, set: &str, series: &[&Series]) -> Result<(), FigureError> {
    let fail = draw_error(path);
    let rows = series.len().max(1);
    let entries: Vec<_> = JOINT_NAMES
        .iter()
        .zip(JOINT_COLOURS)
        .map(|(name, colour)| (name.to_string(), colour, Stroke::Solid(1)))
        .collect();
    let root = SVGBackend::new(path, (WIDTH, 170 * rows as u32 + 70)).into_drawing_area();
    let panels = head(&root, &format!("Commanded joint speeds q̇_d, {set}"), &entries).map_err(|e| fail(&e))?;
    let panels = panels.split_evenly((rows, 1));
    let end = duration(series);
    for (row, (s, area)) in series.iter().zip(panels.iter()).enumerate() {
        let (lo, hi) = range(s.samples.iter().flat_map(|x| x.qd.iter().copied()), 0.2);
        let label = s.controller.label();
        let mut chart =
            time_panel(area, Some(&label), end, (lo, hi), "q̇_d (rad/s)", 1, row + 1 == rows).map_err(|e| fail(&e))?;
        for (joint, &colour) in JOINT_COLOURS.iter().enumerate() {
            chart
                .draw_series(LineSeries::new(s.samples.iter().map(|x| (x.t, x.qd[joint])), colour))
                .map_err(|e| fail(&e))?;
        }
    }
    root.present().map_err(|e| fail(&e))?;
    drop(root);
    export::subscripts_in(path)
}

/// A chart with two linear f64 axes.
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// One panel over time 0..`end` s: its caption (if any), a light grid, the y axis named, the
/// time axis named under the bottom panel only, at least `decimals` on the y labels (more where
/// the range is so small that its ticks would print alike: 0.1, 0.1, 0.2, 0.2).
fn time_panel<'a, DB: DrawingBackend + 'a>(
    area: &'a DrawingArea<DB, Shift>,
    caption: Option<&str>,
    end: f64,
    (lo, hi): (f64, f64),
    y_desc: &str,
    decimals: usize,
    bottom: bool,
) -> Result<Chart<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let mut builder = ChartBuilder::on(area);
    if let Some(caption) = caption {
        builder.caption(caption, ("sans-serif", CAPTION_PX));
    }
    let mut chart = builder
        .margin(6)
        .margin_right(14)
        .x_label_area_size(if bottom { 36 } else { 22 })
        .y_label_area_size(58)
        .build_cartesian_2d(0.0..end, lo..hi)?;
    let x_label = |v: &f64| format!("{v:.0}");
    // About ten labels: a tick step of a tenth of the range needs its first significant digit.
    let decimals = decimals.max((-((hi - lo) / 10.0).log10()).ceil().clamp(0.0, 6.0) as usize);
    // No "-0.00": a value that rounds to zero is written as zero.
    let y_label = |v: &f64| {
        let zero = 0.5 * 10f64.powi(-(decimals as i32));
        format!("{:.decimals$}", if v.abs() < zero { 0.0 } else { *v })
    };
    let mut mesh = chart.configure_mesh();
    mesh.light_line_style(WHITE)
        .bold_line_style(RGBColor(225, 225, 225))
        .label_style(("sans-serif", TEXT_PX))
        .axis_desc_style(("sans-serif", TEXT_PX))
        .y_desc(y_desc)
        .x_label_formatter(&x_label)
        .y_label_formatter(&y_label);
    if bottom {
        mesh.x_desc("t (s)");
    }
    mesh.draw()?;
    Ok(chart)
}

/// One training's learning curve, named for the legend (`exact box`, `ellipsoid`).
#[derive(Debug, Clone, PartialEq)]
pub struct LabelledCurve {
    pub label: String,
    pub points: Vec<CurvePoint>,
}

impl LabelledCurve {
    /// A training's curve, named by what its reward measured the obstacle distance to (the
    /// `obstacle_model` of its `policy.json` provenance: `exact` or `ellipsoid`).
    pub fn of_training(obstacle_model: Option<&str>, points: Vec<CurvePoint>) -> Self {
        let label = match obstacle_model {
            Some("exact") | None => "exact box",
            Some("ellipsoid") => "ellipsoid",
            Some(other) => other,
        };
        Self {
            label: label.to_owned(),
            points,
        }
    }
}

/// Episodes averaged in a learning curve's bold line.
const CURVE_WINDOW: usize = 20;

/// The 20-episode moving average of a curve's J_n, per episode.
fn moving_average(curve: &[CurvePoint]) -> Vec<(f64, f64)> {
    (0..curve.len())
        .map(|i| {
            let finite: Vec<f64> = curve[i.saturating_sub(CURVE_WINDOW - 1)..=i]
                .iter()
                .map(|r| r.j_n)
                .filter(|s| s.is_finite())
                .collect();
            (
                curve[i].episode as f64,
                finite.iter().sum::<f64>() / finite.len().max(1) as f64,
            )
        })
        .collect()
}

/// The learning curves, like the paper's Fig. 4 (the exact box's and the ellipsoid's training
/// when both are given): J_n per episode (light) and its 20-episode moving average (bold), in
/// ×10⁴ as the tables print J_n; the axis follows the averages (single early episodes can be far
/// lower).
pub fn learning_curve(path: &Path, curves: &[LabelledCurve]) -> Result<(), FigureError> {
    let fail = draw_error(path);
    let averages: Vec<Vec<(f64, f64)>> = curves.iter().map(|c| moving_average(&c.points)).collect();
    let lowest = averages
        .iter()
        .flatten()
        .map(|(_, v)| *v / 1e4)
        .filter(|v| v.is_finite())
        .fold(-1e-4f64, f64::min)
        * 1.1;
    let episodes = curves
        .iter()
        .filter_map(|c| c.points.last())
        .map(|p| p.episode + 1)
        .max()
        .unwrap_or(1) as f64;
    let mut entries = Vec::new();
    for (k, c) in curves.iter().enumerate() {
        let colour = CURVE_COLOURS[k % CURVE_COLOURS.len()];
        let name = if curves.len() > 1 {
            format!("{}: ", c.label)
        } else {
            String::new()
        };
        entries.push((format!("{name}J_n per episode"), light(colour), Stroke::Solid(1)));
        entries.push((
            format!("{name}{CURVE_WINDOW}-episode average"),
            colour,
            Stroke::Solid(2),
        ));
    }
    let root = SVGBackend::new(path, (WIDTH, 420)).into_drawing_area();
    let title = match curves {
        [one] => format!("NAF learning curve ({})", one.label),
        _ => "NAF learning curves".to_owned(),
    };
    let panel = head(&root, &title, &entries).map_err(|e| fail(&e))?;
    draw_curves(&panel, curves, &averages, lowest, episodes).map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))?;
    drop(root);
    export::subscripts_in(path)
}

fn draw_curves<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    curves: &[LabelledCurve],
    averages: &[Vec<(f64, f64)>],
    lowest: f64,
    episodes: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let mut chart = ChartBuilder::on(area)
        .margin(8)
        .margin_right(16)
        .x_label_area_size(36)
        .y_label_area_size(58)
        .build_cartesian_2d(0f64..episodes, lowest..0.0)?;
    chart
        .configure_mesh()
        .light_line_style(WHITE)
        .bold_line_style(RGBColor(225, 225, 225))
        .label_style(("sans-serif", TEXT_PX))
        .axis_desc_style(("sans-serif", TEXT_PX))
        .x_desc("episode")
        .y_desc("J_n (×10⁴)")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.1}"))
        .draw()?;
    for (k, curve) in curves.iter().enumerate() {
        let colour = CURVE_COLOURS[k % CURVE_COLOURS.len()];
        let points = curve
            .points
            .iter()
            .map(|r| (r.episode as f64, r.j_n / 1e4))
            .filter(|(_, j)| j.is_finite() && *j >= lowest);
        chart.draw_series(LineSeries::new(points, light(colour).stroke_width(1)))?;
    }
    for (k, average) in averages.iter().enumerate() {
        let colour = CURVE_COLOURS[k % CURVE_COLOURS.len()];
        chart.draw_series(LineSeries::new(
            average.iter().map(|(e, j)| (*e, j / 1e4)),
            colour.stroke_width(2),
        ))?;
    }
    Ok(())
}

/// ROC curves of the out-of-distribution monitor (`bench ood`): one per kind of positive state,
/// its AUROC in the legend, the point at the monitor's `threshold` marked on each.
pub fn roc(path: &Path, curves: &[(String, f64, &[super::roc::RocPoint])], threshold: f64) -> Result<(), FigureError> {
    let fail = draw_error(path);
    let root = SVGBackend::new(path, (WIDTH, 640)).into_drawing_area();
    draw_roc(&root, curves, threshold).map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))?;
    drop(root);
    export::subscripts_in(path)
}

fn draw_roc<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    curves: &[(String, f64, &[super::roc::RocPoint])],
    threshold: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(root)
        .caption(
            "Out-of-distribution score against set 1 states",
            ("sans-serif", TITLE_PX),
        )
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
        .label_style(("sans-serif", TEXT_PX))
        .axis_desc_style(("sans-serif", TEXT_PX))
        .draw()?;
    chart.draw_series(LineSeries::new([(0.0, 0.0), (1.0, 1.0)], BLACK.mix(0.3)))?;
    for (k, (name, auroc, curve)) in curves.iter().enumerate() {
        let colour = CURVE_COLOURS[k % CURVE_COLOURS.len()];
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
        .label_font(("sans-serif", TEXT_PX))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.3))
        .position(SeriesLabelPosition::LowerRight)
        .draw()
}

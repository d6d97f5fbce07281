//! The layout the Rerun viewer opens our recordings in (their blueprint), for the lanes a
//! recording has:
//!
//! - left, in tabs: one 3D view per lane side by side (as the paper's Figs. 5 and 12 show the
//!   controllers apart), the overlay of every lane, and the overlay with the sphere covers; each
//!   looks from a fixed eye above the front right of the table, so that neither the box nor an
//!   arm hides the reference; below them, the events log;
//! - right, in tabs: tracking as p_e against p_d per axis (the paper's Figs. 7, 9, 11), the
//!   errors and returns, each lane's reward terms, each lane's joint speeds, and the compute
//!   time with the shield's and the policy monitor's figures; each legend at the top right, off
//!   the run's start;
//! - the blueprint, selection and time panels collapsed, so that the views get the room, and
//!   the time following the data: a finished recording opens at its end, not playing from 0.
//!
//! Only this file and `rerun.rs` know the Rerun SDK; the entity paths are `rerun.rs`'s.

use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Duration;

use re_sdk::RecordingStreamBuilder;
use re_sdk::blueprint::components::{PanelState, PlayState};
use re_sdk::blueprint::{
    Blueprint, BlueprintActivation, BlueprintPanel, ContainerLike, Grid, Horizontal, SelectionPanel, Spatial3DView,
    Tabs, TextLogView, TimePanel, TimeSeriesView, Vertical,
};
use re_sdk::log::LogMsg;
use re_sdk::sink::{LogSink, SinkFlushError};
use re_sdk_types::blueprint::archetypes::{EyeControls3D, PlotLegend};
use re_sdk_types::blueprint::components::{Corner2D, Eye3DKind};

use super::APPLICATION;
use crate::sync::lock;

/// Where the 3D views look from and at (m, world frame; z up): 2.8 m from the middle of the
/// reference's workspace, 30° to the right of the arm's front and 40° above the table, so that
/// the box hides neither the reference nor the arm, and a lane's view half the window wide
/// still holds the whole workspace.
const EYE: [f32; 3] = [2.21, -0.92, 1.95];
const LOOK_AT: [f32; 3] = [0.35, 0.15, 0.15];

/// Layouts made for different lane lists, at most: each costs the process the SDK's memory-sink
/// threads, which never end (see [`messages`]). Beyond it, recordings get [`LANE_FREE`]'s.
const MAX_LAYOUTS: usize = 32;

/// The per-lane views of a lane list past [`MAX_LAYOUTS`] are left out (the overlay and the
/// plots by quantity still show every lane).
const LANE_FREE: &[String] = &[];

/// The entity paths the views show (`rerun.rs` logs under them).
pub(super) mod paths {
    pub const WORLD: &str = "world";
    pub const EVENTS: &str = "events";

    /// A lane's arm and tool.
    pub fn lane(lane: &str) -> String {
        format!("{WORLD}/lanes/{lane}")
    }

    /// A lane's sphere cover (one subtree for every lane's: one toggle hides them all).
    pub fn cover(lane: &str) -> String {
        format!("{WORLD}/cover/{lane}")
    }

    /// The tracking plot of one axis (`x`, `y`, `z`): p_d under `p_d`, each lane's p_e under
    /// its name.
    pub fn tracking(axis: &str) -> String {
        format!("plots/tracking/{axis}")
    }

    /// A lane's reward terms r_T, r_U, r_O (27)–(29).
    pub fn reward(lane: &str) -> String {
        format!("plots/reward/{lane}")
    }

    /// A lane's joint-speed commands, one series per joint.
    pub fn joint_speeds(lane: &str) -> String {
        format!("plots/joint_speeds/{lane}")
    }

    /// A quantity compared across lanes: one series per lane.
    pub fn quantity(name: &str) -> String {
        format!("plots/{name}")
    }
}

/// The quantities compared across lanes in one view each, by tab: entity under `plots/`, and
/// the view's title.
pub(super) const ERRORS_AND_RETURNS: [(&str, &str); 4] = [
    ("tracking_error", "tracking error ‖p_e − p_d‖ (m)"),
    ("d_O", "d_O, distance to obstacles (m)"),
    ("J_n", "J_n (39)"),
    ("J_hat_n", "Ĵ_n (40)"),
];
pub(super) const COMPUTE_AND_SHIELD: [(&str, &str); 6] = [
    ("compute_us", "compute time (µs)"),
    // The safety shield's, on shielded lanes: its largest change to the command in each tick,
    // and the smallest clearance of its sphere model.
    ("shield_correction", "shield: largest ‖u − u_nom‖ per tick (rad/s)"),
    ("shield_min_h", "shield: smallest clearance h (m)"),
    // Learned lanes': the policy's out-of-distribution score and its failure score, each in
    // units of its threshold, and who commanded (1: the MPC a hybrid handed over to, 0: the
    // policy).
    (
        "ood_score",
        "out-of-distribution score ÷ threshold (> 1: out of distribution)",
    ),
    ("failure_score", "failure score ÷ threshold (> 1: failure predicted)"),
    ("mpc_in_charge", "MPC in charge (1) or the policy (0)"),
];

/// The axes of the tracking tab.
pub(super) const AXES: [&str; 3] = ["x", "y", "z"];

/// A 3D view of the world from the fixed eye, showing `contents`.
fn world_view(name: &str, contents: Vec<String>) -> (ContainerLike, String) {
    let view: ContainerLike = Spatial3DView::new(name)
        .with_origin(paths::WORLD)
        .with_contents(contents)
        .into();
    let path = view_path(&view);
    (view, path)
}

/// The 3D views, in tabs: one per lane (the scene, the reference and that lane only) and the
/// overlay of every lane, the arms as meshes; then the same overlay with the sphere covers the
/// MPC and the shield reason with, on a tab of its own (over the meshes it hid them). A single
/// lane gets its view and the cover's. Also each view's blueprint path, for its eye.
fn world_views(lanes: &[String]) -> (ContainerLike, Vec<String>) {
    let without_cover = || vec!["+ $origin/**".to_owned(), "- $origin/cover/**".to_owned()];
    let (overlay, overlay_path) = world_view("all lanes", without_cover());
    let (cover, cover_path) = world_view("sphere cover", vec!["+ $origin/**".to_owned()]);
    if lanes.len() < 2 {
        let tabs = Tabs::new([overlay, cover]).with_name("3D");
        return (tabs.into(), vec![overlay_path, cover_path]);
    }
    let mut eyes = Vec::new();
    let side_by_side: Vec<ContainerLike> = lanes
        .iter()
        .map(|lane| {
            let (view, path) = world_view(
                lane,
                vec![
                    "+ $origin/**".to_owned(),
                    "- $origin/lanes/**".to_owned(),
                    "- $origin/cover/**".to_owned(),
                    format!("+ /{}/**", paths::lane(lane)),
                ],
            );
            eyes.push(path);
            view
        })
        .collect();
    eyes.extend([overlay_path, cover_path]);
    // Two lanes side by side; more in a grid, each view as large as the room allows (four in a
    // row were a quarter of the width each, the arm small and cut).
    let lanes_view: ContainerLike = if side_by_side.len() > 2 {
        Grid::new(side_by_side).with_name("side by side").into()
    } else {
        Horizontal::new(side_by_side).with_name("side by side").into()
    };
    let tabs = Tabs::new([lanes_view, overlay, cover]).with_name("3D");
    (tabs.into(), eyes)
}

/// The blueprint path of a view (empty for a container, which has none of a view's properties).
fn view_path(view: &ContainerLike) -> String {
    match view {
        ContainerLike::View(v) => v.blueprint_path().to_string(),
        _ => String::new(),
    }
}

/// A time-series view of `origin`'s series; its path goes to `legends`, whose legend is put off
/// the run's start ([`made`]).
fn series(legends: &RefCell<Vec<String>>, title: impl Into<String>, origin: String) -> ContainerLike {
    let view: ContainerLike = TimeSeriesView::new(title).with_origin(origin).into();
    legends.borrow_mut().push(view_path(&view));
    view
}

/// The plot tabs, and the blueprint paths of their time-series views.
fn plots(lanes: &[String]) -> (ContainerLike, Vec<String>) {
    let legends = RefCell::new(Vec::new());
    let series = |title: String, origin: String| series(&legends, title, origin);
    // With a hybrid, who is in charge sits under the tracking, on the tab the viewer opens on.
    let in_charge = lanes.iter().any(|lane| lane.starts_with("hybrid")).then(|| {
        series(
            "MPC in charge (1) or the policy (0)".to_owned(),
            paths::quantity("mpc_in_charge"),
        )
    });
    let tracking = Vertical::new(
        AXES.iter()
            .map(|axis| series(format!("{axis}: p_e against p_d (m)"), paths::tracking(axis)))
            .chain(in_charge),
    )
    .with_name("tracking");
    let by_quantity = |quantities: &[(&str, &str)], name: &str| {
        Grid::new(
            quantities
                .iter()
                .map(|(entity, title)| series((*title).to_owned(), paths::quantity(entity))),
        )
        .with_name(name)
    };
    let reward = Vertical::new(lanes.iter().map(|lane| {
        series(
            format!("{lane}: reward terms r_T (27), r_U (28), r_O (29)"),
            paths::reward(lane),
        )
    }))
    .with_name("reward terms");
    let joints = Vertical::new(lanes.iter().map(|lane| {
        series(
            format!("{lane}: joint-speed commands (rad/s)"),
            paths::joint_speeds(lane),
        )
    }))
    .with_name("joint speeds");
    let mut tabs: Vec<ContainerLike> = vec![
        tracking.into(),
        by_quantity(&ERRORS_AND_RETURNS, "errors and returns").into(),
    ];
    if !lanes.is_empty() {
        tabs.push(reward.into());
        tabs.push(joints.into());
    }
    tabs.push(by_quantity(&COMPUTE_AND_SHIELD, "compute and shield").into());
    let tabs = Tabs::new(tabs).with_name("plots").into();
    (tabs, legends.into_inner())
}

/// The whole layout for `lanes`, and the blueprint paths of its 3D views and of its plots.
fn layout(lanes: &[String]) -> (Blueprint, Vec<String>, Vec<String>) {
    let (world, eyes) = world_views(lanes);
    let (plots, legends) = plots(lanes);
    let blueprint = Blueprint::new(
        Horizontal::new([
            Vertical::new([world, TextLogView::new("events").with_origin(paths::EVENTS).into()])
                .with_row_shares([5.0, 1.0])
                .into(),
            plots,
        ])
        .with_column_shares([3.0, 2.0]),
    )
    .with_auto_views(false)
    .with_blueprint_panel(BlueprintPanel::from_state(PanelState::Collapsed))
    .with_selection_panel(SelectionPanel::from_state(PanelState::Collapsed))
    // Opened on the whole run: the time at its end, the plots full, nothing playing from t = 0.
    .with_time_panel(
        TimePanel::new()
            .with_state(PanelState::Collapsed)
            .with_play_state(PlayState::Following),
    );
    (blueprint, eyes, legends)
}

/// A sink that keeps what it is sent.
#[derive(Clone, Default)]
struct Kept(Arc<Mutex<Vec<LogMsg>>>);

impl LogSink for Kept {
    fn send(&self, msg: LogMsg) {
        lock(&self.0).push(msg);
    }

    fn flush_blocking(&self, _timeout: Duration) -> Result<(), SinkFlushError> {
        Ok(())
    }
}

/// The layout's messages: the SDK's, with each 3D view's eye (a view property the Rust SDK
/// has no call for) added to the same blueprint store before its activation.
fn made(lanes: &[String]) -> Result<Vec<LogMsg>, String> {
    let (blueprint, eyes, legends) = layout(lanes);
    let kept = Kept::default();
    let carrier = RecordingStreamBuilder::new(APPLICATION)
        .buffered()
        .map_err(|e| e.to_string())?;
    carrier.set_sink(Box::new(kept.clone()));
    blueprint
        .send(&carrier, BlueprintActivation::default())
        .map_err(|e| e.to_string())?;
    carrier.flush_blocking().map_err(|e| e.to_string())?;
    let carrier_id = carrier.store_info().map(|info| info.store_id);
    drop(carrier);
    // The carrier's own store announcement stays behind; the blueprint's messages go on.
    let mut messages: Vec<LogMsg> = std::mem::take(&mut *lock(&kept.0))
        .into_iter()
        .filter(|m| Some(m.store_id()) != carrier_id.as_ref())
        .collect();
    let Some(blueprint_id) = messages.first().map(|m| m.store_id().clone()) else {
        return Err("the SDK made an empty blueprint".to_owned());
    };

    let properties = Kept::default();
    let stream = RecordingStreamBuilder::new(APPLICATION)
        .recording_id(blueprint_id.recording_id().clone())
        .blueprint()
        .buffered()
        .map_err(|e| e.to_string())?;
    stream.set_sink(Box::new(properties.clone()));
    stream.set_time_sequence("blueprint", 0);
    let eye = EyeControls3D::new()
        .with_kind(Eye3DKind::Orbital)
        .with_position(EYE)
        .with_look_target(LOOK_AT)
        .with_eye_up([0.0, 0.0, 1.0]);
    for view in &eyes {
        stream
            .log(format!("{view}/EyeControls3D"), &eye)
            .map_err(|e| e.to_string())?;
    }
    // The viewer puts a plot's legend at its left, over the run's first second (the approach,
    // where the lanes differ most): at the right top instead.
    let legend = PlotLegend::new().with_corner(Corner2D::RightTop);
    for view in &legends {
        stream
            .log(format!("{view}/PlotLegend"), &legend)
            .map_err(|e| e.to_string())?;
    }
    stream.flush_blocking().map_err(|e| e.to_string())?;
    drop(stream);
    let rows = std::mem::take(&mut *lock(&properties.0))
        .into_iter()
        .filter(|m| matches!(m, LogMsg::ArrowMsg(..)));
    let activation = messages
        .iter()
        .position(|m| matches!(m, LogMsg::BlueprintActivationCommand(_)))
        .unwrap_or(messages.len());
    messages.splice(activation..activation, rows);
    Ok(messages)
}

/// The blueprint's messages for a recording of `lanes`, made once per lane list and copied
/// into every file. re_sdk 0.36 makes a blueprint through a memory-sink stream whose storage
/// holds the stream itself, so that stream and its two threads never end: made for every
/// recording, that leaked two threads per console session; made once per lane list (at most
/// [`MAX_LAYOUTS`] of them), the process keeps a few.
pub(super) fn messages(lanes: &[String]) -> Result<Arc<[LogMsg]>, String> {
    type Layouts = Mutex<HashMap<Vec<String>, Result<Arc<[LogMsg]>, String>>>;
    static LAYOUTS: OnceLock<Layouts> = OnceLock::new();
    let mut layouts = lock(LAYOUTS.get_or_init(Layouts::default));
    let lanes = if layouts.contains_key(lanes) || layouts.len() < MAX_LAYOUTS {
        lanes
    } else {
        LANE_FREE
    };
    layouts
        .entry(lanes.to_vec())
        .or_insert_with(|| made(lanes).map(Arc::from))
        .clone()
}

// The console's wire formats: the websocket frames and the REST bodies (see the README's
// protocol section; the server side is server/live/wire.rs for the frames and server/api/ for
// the REST bodies and the websocket's messages).

export type Vec3 = [number, number, number];

export interface RewardTerms {
  r: number;
  r_t: number;
  r_u: number;
  r_o: number;
  r_hat: number;
}

export interface LaneFrame {
  lane: number;
  controller: string;
  /** The time of the state this lane last reached (s since its episode began). */
  t: number;
  q: number[];
  qd: number[];
  p_e: Vec3;
  p_d: Vec3;
  reward: RewardTerms;
  d_o: number | null;
  collision: boolean;
  /** How far p_d was from the nearest obstacle (m); null with none. */
  reference_clearance_m: number | null;
  J_n: number;
  J_hat_n: number;
  compute_us: number;
  steps: number;
  collision_steps: number;
  /** Contacts: runs of steps with d_O ≤ 0, counted once each. */
  contact_events: number;
  /** Ticks a hybrid lane handed over to the MPC (0 on every other lane). */
  handed_over_steps: number;
  min_distance_m: number | null;
  tracking_rmse_m: number;
  /** The lag behind the hand where that is safe: ‖p_e − p_d‖ once the reference has been 10 cm
   *  from every obstacle for 1 s, its median and 90th percentile so far (m, to the mm); null
   *  before it has. */
  free_space_lag_median_m: number | null;
  free_space_lag_p90_m: number | null;
  /** Time the tool stood still more than 5 cm from a reference in free space (s). */
  stalled_s: number;
  compute_mean_us: number;
  compute_max_us: number;
  held: boolean;
  missed_ticks: number;
  /** Commands computed too late for their tick, and replaced by a stop. */
  overruns: number;
  /** The safety shield filters this lane's commands. */
  shielded: boolean;
  /** What the shield did this tick; null on raw lanes and held ticks. */
  intervention: Intervention | null;
  /** The cover spheres whose barriers bound this tick's command: [x, y, z, radius] (m). */
  shield_spheres: number[][];
  /** Where each box of the scene is this tick (m), in the scene's order: boxes move along their
   *  paths and where the operator drags them. */
  box_centers: Vec3[];
  /** A learned lane's out-of-distribution score and who commanded this tick; null on others. */
  watch: Watch | null;
  error: string | null;
  /** Live: the stages of the latest operator target's way to the arm (ms), from the first tick
   *  that used it; null before one has, and in trace sessions. */
  latency: Latency | null;
}

/** A live target's way to the arm, stage by stage (ms). */
export interface Latency {
  /** From the input on the page to the server; null where the page did not stamp it. */
  input_to_server_ms: number | null;
  target_to_tick_ms: number;
  tick_to_lane_ms: number;
  controller_ms: number;
  link_ms: number;
  total_ms: number;
  /** After the total: from the command on the link to the arm's state the lane reads next. */
  link_to_arm_ms: number;
}

/** What a learned controller (drl, drl-scene, hybrid) knows of its tick. */
export interface Watch {
  /** The policy's out-of-distribution score, and the threshold above which the state is out of
   *  its training distribution; null for a policy without a monitor. */
  ood_score: number | null;
  threshold: number | null;
  /** Who computed the command: the policy, or the MPC a hybrid handed over to. */
  in_charge: "policy" | "mpc";
  /** The policy's failure score in units of its calibrated threshold, and that threshold (1):
   *  above it the policy is predicted to fail within half a second (a hybrid hands over on
   *  it); null for a policy without a failure predictor. */
  failure_score: number | null;
  failure_threshold: number | null;
}

/** The safety shield's work during one tick of a lane. */
export interface Intervention {
  /** Commands checked (2 ms sub-steps or state packets), and those it changed. */
  checks: number;
  modified: number;
  /** The largest change ‖u − u_nom‖ (rad/s). */
  correction_max: number;
  /** The smallest clearance of its sphere model (m). */
  min_h_m: number | null;
  /** No motion towards the reference was safe at some point of the tick. */
  held_back: boolean;
  /** The cover spheres that bound the command, one bit per sphere index. */
  constraining: number;
}

export type Source = { kind: "live" } | { kind: "trace"; id: string };

export interface SessionStatus {
  id: number;
  /** Whose cost the controllers optimise: the operator's (follow the hand) or the paper's. */
  profile: "teleop" | "paper";
  state: "playing" | "paused" | "finished" | "stopped" | "failed";
  source: Source;
  lanes: string[];
  /** Each lane's colour (`#rrggbb`): its controller's, shaded for a controller's second lane. */
  lane_colours: string[];
  speed: number;
  ref_t: number;
  duration_s: number | null;
  /** The reference is moving to the trace's point at ref_t (the start, or a seek's) at the speed
   *  limit, from where the tool stands; the trace's time waits for it. */
  approaching: boolean;
  estop: boolean;
  recording: string | null;
  /** Why the session's recording failed (it is readable up to its last flush); null if it did not. */
  recording_error: string | null;
  /** Per lane, why the scene is not one its learned policy was trained in (a box moved, another
   *  added); null where it is, or the lane has no policy. */
  lane_notices: (string | null)[];
}

export interface TickFrame {
  type: "tick";
  t: number;
  k: number;
  session: SessionStatus;
  p_d: Vec3;
  operator_active: boolean;
  lanes: LaneFrame[];
}

export interface SessionEvent {
  type: "session";
  event: string;
  session: SessionStatus;
}

export interface ErrorEvent {
  type: "error";
  message: string;
}

export interface AuthorityMessage {
  type: "authority";
  role: "operator" | "viewer";
  lease: string | null;
  token_required: boolean;
  operator: string | null;
}

/** The server's acknowledgement of this client's E-STOP: the latch is set, every arm holds. */
export interface EstopAck {
  type: "estop";
  latched: true;
  session: SessionStatus | null;
}

/** The scene was replaced; `restarted` is the session that restarted in it (null: it stayed stopped). */
export interface SceneEvent {
  type: "scene";
  scene: Scene;
  /// The session restarted in the new scene; null when none did.
  restarted: SessionStatus | null;
  /// The box let go after a drag in the running session (which goes on); null for a new scene.
  placed: string | null;
}

/** The server's clock (ms since the Unix epoch), on connecting and every 10 s: answered with a
 *  `ClockReply`, so that the server can age this page's stamped targets on its own clock. */
export interface ClockEvent {
  type: "clock";
  server_ms: number;
}

export type ServerMessage = TickFrame | SessionEvent | ErrorEvent | AuthorityMessage | EstopAck | SceneEvent | ClockEvent;

export interface TraceInfo {
  id: string;
  name: string;
  kind: "builtin" | "uploaded";
  duration_s: number;
  samples: number;
  description: string;
}

export interface UploadError {
  message: string;
  line: number | null;
  column: number | null;
  sample: number | null;
  reason: string;
}

export interface Scene {
  table: { height: number } | null;
  box: SceneBox[];
}

/** A box of the scene: its centre at t = 0, and how it moves (neither: it stands still). */
export interface SceneBox {
  name: string;
  center: Vec3;
  size: Vec3;
  /** Constant velocity (m/s) from `center`. */
  velocity?: Vec3;
  /** A scripted path from `center`: centres at times (s), then hold or back-and-forth. */
  path?: { waypoints: { t: number; center: Vec3 }[]; then: "hold" | "back-and-forth" };
}

export interface Model {
  cover: { name: string; spheres: { link: string; center: Vec3; radius: number }[] };
  ellipsoids: { name: string; center: Vec3; semi_axes: Vec3 }[];
  period_s: number;
  home: number[];
  /** The link whose frame every streamed position is in (UR's `base`). */
  world_link: string;
  tool_link: string;
  heartbeat_timeout_s: number;
  /** Which lanes run under the shield when a session's request names none. */
  shield_default: ShieldDefaults;
}

/** The shield's default: for live teleop, for traces, and whether it is fixed (a real arm). */
export interface ShieldDefaults {
  live: boolean;
  trace: boolean;
  fixed: boolean;
}

export interface Controller {
  name: string;
  /** As figures name it ("DRL", "MPC"). */
  label: string;
  description: string;
  /** The colour it is drawn in everywhere (`#rrggbb`). */
  colour: string;
  /** Its ticks carry a learned policy's out-of-distribution score (`watch`). */
  watched: boolean;
  /** It hands over between a policy and the MPC (`watch.in_charge` says who commands). */
  hands_over: boolean;
}

export interface RecordingInfo {
  name: string;
  bytes: number;
  modified_unix_s: number;
  url: string;
  open_command: string;
}

export interface RecordingList {
  enabled: boolean;
  message?: string;
  dir?: string;
  viewer?: string;
  recordings: RecordingInfo[];
}

// What the page sends over the websocket (server/api/messages.rs parses it, refusing any other
// field; tests/it/protocol.rs checks each of these against that parser).

/** The live reference p_d (m, robot base frame); also a heartbeat. */
export interface TargetMessage {
  type: "target";
  p: Vec3;
  /** When this page sent it, on its clock (ms since the Unix epoch): the server refuses a target
   *  older than its staleness limit when it arrives. */
  sent_ms?: number;
  /** When the input it comes from happened (a key, the pointer, a camera frame's capture), on
   *  the same clock, at most 10 s before `sent_ms`: the latency figures count from here. */
  input_ms?: number;
}

/** The answer to a `ClockEvent`: its time back, and this page's own. */
export interface ClockReply {
  type: "clock";
  server_ms: number;
  client_ms: number;
}

/** "The operator is here": a live session holds its arms 0.5 s after the last one. */
export interface HeartbeatMessage {
  type: "heartbeat";
}

/** Stop every arm now (anyone watching may send it). */
export interface EstopMessage {
  type: "estop";
}

/** Playback control of the running session. */
export interface SessionPlayMessage {
  type: "session";
  command: "play" | "pause" | "stop";
}

export interface SessionSeekMessage {
  type: "session";
  command: "seek";
  t: number;
}

export interface SessionSpeedMessage {
  type: "session";
  command: "speed";
  speed: number;
}

/** Take control (the token only where one is required; the name is what others see). */
export interface ClaimMessage {
  type: "claim";
  token?: string;
  name?: string;
}

/** Give control up. */
export interface ReleaseMessage {
  type: "release";
}

/** Drag a box of the scene while a session runs; `done` (let go) keeps it there. */
export interface MoveBoxMessage {
  type: "move_box";
  name: string;
  center: Vec3;
  done?: boolean;
}

export type ClientMessage =
  | TargetMessage
  | ClockReply
  | HeartbeatMessage
  | EstopMessage
  | SessionPlayMessage
  | SessionSeekMessage
  | SessionSpeedMessage
  | ClaimMessage
  | ReleaseMessage
  | MoveBoxMessage;

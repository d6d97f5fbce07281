//! Session recordings: the store's names (no way out of its directory), a console session
//! streamed to its `.rrd` while it runs, listed and served by the REST API, `run --record`, and
//! a disk that fills while recording (the run finishes, the session goes on, the written part
//! stays).
//! What the files hold is checked by Rerun's own reader in `tests/python/rerun_check.py`.
//!
//! Past 650 lines on purpose: one file per component under test, and the recordings' cases
//! (files, the console's sessions, a full disk, the viewer's layout) share its helpers.

use shared_control::link::SimLink;
use std::net::SocketAddr;
use std::path::Path;
use std::time::{Duration, Instant};

use serde_json::json;
use shared_control::api::ConsoleOptions;
use shared_control::control::{ControllerKind, lane_colours};
use shared_control::live::station::StationOptions;
use shared_control::record::events::{LaneMoment, Level, SessionEvents, SessionMoment};
use shared_control::record::store::{RecordingStore, StoreError, utc_stamp};
use shared_control::record::{RecordedLane, Recording, RecordingTarget};
use shared_control::reference::synth::{self, TraceSet};

use crate::api::{http, send_json, start_console};
use crate::common::setup;

#[test]
fn file_names_carry_the_utc_time_and_nothing_else_is_served() {
    assert_eq!(utc_stamp(0), "19700101-000000");
    assert_eq!(utc_stamp(1_797_296_688), "20261215-010448");
    assert_eq!(utc_stamp(951_782_400), "20000229-000000");

    let dir = tempfile::tempdir().expect("temp dir");
    let store = RecordingStore::open(&dir.path().join("recordings")).expect("store");
    let file = store.create_session_file(7).expect("created");
    let path = file.path().to_owned();
    let name = path.file_name().and_then(|n| n.to_str()).expect("name").to_owned();
    assert!(name.starts_with("session-") && name.ends_with("-7.rrd"), "{name}");
    // A second server on the same directory, in the same second, with the same session number,
    // gets a file of its own.
    let other = RecordingStore::open(&dir.path().join("recordings")).expect("store");
    let second = other.create_session_file(7).expect("created");
    assert_ne!(second.path(), path);
    assert!(
        second.path().to_string_lossy().ends_with("-7-2.rrd"),
        "{}",
        second.path().display()
    );
    std::fs::remove_file(second.path()).expect("remove");

    std::fs::write(store.dir().join("notes.txt"), b"x").expect("write");
    std::fs::write(dir.path().join("outside.rrd"), b"x").expect("write");
    // Planted: a link to a file outside, and a link to one inside.
    std::os::unix::fs::symlink("/etc/passwd", store.dir().join("evil.rrd")).expect("symlink");
    std::os::unix::fs::symlink(&path, store.dir().join("alias.rrd")).expect("symlink");
    // Neither listed nor served until it is a Rerun file (a session that has not written its
    // header yet, or failed to).
    assert!(store.list().is_empty(), "{:?}", store.list());
    assert!(matches!(store.open_recording(&name), Err(StoreError::NotFound(_))));
    std::fs::write(&path, b"RRF2 and the rest").expect("write");
    let listed: Vec<String> = store.list().into_iter().map(|e| e.name).collect();
    assert_eq!(listed, vec![name.clone()]);
    let mut served = String::new();
    std::io::Read::read_to_string(&mut store.open_recording(&name).expect("served"), &mut served).expect("read");
    assert_eq!(served, "RRF2 and the rest", "from its first byte");
    for planted in ["evil.rrd", "alias.rrd"] {
        assert_eq!(
            store.open_recording(planted).err(),
            Some(StoreError::NotFound(planted.into())),
            "{planted}"
        );
    }
    for bad in ["../outside.rrd", "a/b.rrd", ".hidden.rrd", "notes.txt", "..", ""] {
        assert_eq!(
            store.open_recording(bad).err(),
            Some(StoreError::BadName(bad.to_owned())),
            "{bad}"
        );
    }
    assert_eq!(
        store.open_recording("gone.rrd").err(),
        Some(StoreError::NotFound("gone.rrd".into()))
    );
    drop(file);
}

#[test]
fn the_recordings_directory_is_kept_under_its_limit_oldest_first_never_what_is_written() {
    let dir = tempfile::tempdir().expect("temp dir");
    let store = RecordingStore::open(dir.path()).expect("store").with_max_mb(1);
    // Three finished recordings of 400 KiB, oldest first (a second apart), and a failed start.
    let old: Vec<std::path::PathBuf> = (0..3)
        .map(|i| {
            let path = dir.path().join(format!("session-20260101-00000{i}-{i}.rrd"));
            let mut bytes = b"RRF2".to_vec();
            bytes.resize(400 * 1024, 0);
            std::fs::write(&path, &bytes).expect("write");
            let when = std::time::SystemTime::UNIX_EPOCH + Duration::from_secs(1_000 + i);
            std::fs::File::options()
                .write(true)
                .open(&path)
                .and_then(|f| f.set_modified(when))
                .expect("mtime");
            path
        })
        .collect();
    let failed = dir.path().join("session-20260101-000009-9.rrd");
    std::fs::write(&failed, b"").expect("write");
    // A session being written, then a new one: the oldest goes until the rest fit 1 MiB; the
    // one being written stays although it is older than the others, and the failed start goes.
    let writing = store.create_session_file(10).expect("created");
    std::fs::write(writing.path(), vec![b'R'; 300 * 1024]).expect("write");
    let touched = std::time::SystemTime::UNIX_EPOCH + Duration::from_secs(10);
    std::fs::File::options()
        .write(true)
        .open(writing.path())
        .and_then(|f| f.set_modified(touched))
        .expect("mtime");
    let next = store.create_session_file(11).expect("created");
    let left: Vec<bool> = old.iter().map(|p| p.exists()).collect();
    assert_eq!(left, [false, false, true], "the two oldest deleted");
    assert!(writing.path().exists(), "the file being written stays");
    assert!(!failed.exists(), "a headerless file nothing writes is deleted");
    let total: u64 = std::fs::read_dir(dir.path())
        .expect("dir")
        .filter_map(Result::ok)
        .filter_map(|e| e.metadata().ok())
        .map(|m| m.len())
        .sum();
    assert!(total <= 1024 * 1024, "{total} bytes");
    drop((writing, next));
}

#[test]
fn a_recording_needs_a_lane_and_a_writable_place() {
    let s = setup();
    let dir = tempfile::tempdir().expect("temp dir");
    let target = RecordingTarget::new("test");
    assert!(Recording::create(&dir.path().join("x.rrd"), &target, &s, &[]).is_err());
    let e = Recording::create(
        &dir.path().join("missing/x.rrd"),
        &target,
        &s,
        &RecordedLane::numbered(&[ControllerKind::Drl]),
    )
    .err()
    .expect("no such directory");
    assert!(e.to_string().contains("missing/x.rrd"), "{e}");
}

#[test]
fn an_episode_recording_grows_with_every_flush() {
    let s = setup();
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("episode.rrd");
    let mut recording = Recording::create(
        &path,
        &RecordingTarget::new("direct/set1"),
        &s,
        &RecordedLane::numbered(&[ControllerKind::Direct]),
    )
    .expect("recording");
    let trace = synth::generate(TraceSet::Set1, 1, 0, 10.0);
    let log = shared_control::episode::run(
        &s,
        &trace,
        &mut s.plant().direct(),
        &mut SimLink::at_home(&s.arm_setup()),
        &mut |_| {},
    )
    .expect("episode");
    let mut sizes = Vec::new();
    for (i, step) in log.steps.iter().enumerate() {
        recording.lane_step(0, step).expect("step recorded");
        if (i + 1) % 40 == 0 {
            sizes.push(std::fs::metadata(&path).expect("file").len());
        }
    }
    recording.finish().expect("finished");
    // Flushed every 20 steps: the file is on disk, and growing, while the episode runs.
    assert!(sizes.len() >= 4, "{sizes:?}");
    assert!(sizes.windows(2).all(|w| w[1] > w[0]), "{sizes:?}");
    assert!(sizes[0] > 10_000, "{sizes:?}");

    // A lane the recording does not have is an error, not a panic.
    let other = dir.path().join("other.rrd");
    let mut recording = Recording::create(
        &other,
        &RecordingTarget::new("x"),
        &s,
        &RecordedLane::numbered(&[ControllerKind::Drl]),
    )
    .expect("recording");
    let e = recording.episode(1, &log.steps).expect_err("lane 1 does not exist");
    assert!(e.to_string().contains("lane 1"), "{e}");
}

async fn recording_server(dir: &Path) -> SocketAddr {
    let options = ConsoleOptions {
        station: StationOptions {
            recordings: Some(RecordingStore::open(dir).expect("store")),
            ..StationOptions::default()
        },
        ..ConsoleOptions::default()
    };
    start_console(
        setup().controllers(&Default::default()).expect("shipped policy"),
        options,
    )
    .await
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_console_session_is_recorded_while_it_runs_and_served() {
    let dir = tempfile::tempdir().expect("temp dir");
    let addr = recording_server(dir.path()).await;
    let spec = json!({ "lanes": ["drl", "mpc"], "source": { "kind": "trace", "id": "set1:0" }, "speed": 2 });
    let (status, session) = send_json(addr, "POST", "/api/sessions", &spec).await;
    assert_eq!(status, 201, "{session}");
    let name = session["recording"].as_str().expect("recording name").to_owned();
    let path = dir.path().join(&name);

    tokio::time::sleep(Duration::from_millis(1500)).await;
    let early = std::fs::metadata(&path)
        .expect("the file exists while the session runs")
        .len();
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let later = std::fs::metadata(&path).expect("file").len();
    assert!(
        early > 0 && later > early,
        "streamed to disk: {early} then {later} bytes"
    );

    let (status, listed) = http(addr, "GET", "/api/recordings", "text/plain", b"").await;
    assert_eq!(status, 200);
    let entry = listed["recordings"]
        .as_array()
        .and_then(|list| list.iter().find(|r| r["name"] == name.as_str()))
        .unwrap_or_else(|| panic!("{name} listed in {listed}"));
    assert_eq!(entry["url"], format!("/api/recordings/{name}"));
    assert_eq!(entry["open_command"], format!("rerun {}", path.display()));

    // Replacing the session finishes the file; the download is that file.
    let live = json!({ "lanes": ["drl"], "source": { "kind": "live" } });
    assert_eq!(send_json(addr, "POST", "/api/sessions", &live).await.0, 201);
    let download = download(addr, &format!("/api/recordings/{name}")).await;
    assert_eq!(download, std::fs::read(&path).expect("file"));

    for (bad, code) in [("..%2Fsecret.rrd", 400), ("notes.txt", 400), ("nothing.rrd", 404)] {
        let (status, body) = http(addr, "GET", &format!("/api/recordings/{bad}"), "text/plain", b"").await;
        assert_eq!(status, code, "{bad}: {body}");
        assert!(body["error"]["message"].is_string(), "{body}");
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_session_in_which_no_arm_moved_leaves_no_recording() {
    let dir = tempfile::tempdir().expect("temp dir");
    let addr = recording_server(dir.path()).await;
    // The default session (live, held: nobody is driving) is recorded while it runs…
    let (_, first) = http(addr, "GET", "/api/sessions", "text/plain", b"").await;
    let idle = first["recording"].as_str().expect("a recording name").to_owned();
    tokio::time::sleep(Duration::from_millis(300)).await;
    assert!(dir.path().join(&idle).exists(), "{idle} exists while its session runs");
    // …and leaves nothing once it is replaced without an arm having stepped.
    let spec = json!({ "lanes": ["mpc"], "source": { "kind": "trace", "id": "set1:0" } });
    let (status, second) = send_json(addr, "POST", "/api/sessions", &spec).await;
    assert_eq!(status, 201, "{second}");
    let played = second["recording"].as_str().expect("a recording name").to_owned();
    tokio::time::sleep(Duration::from_millis(800)).await;
    assert!(!dir.path().join(&idle).exists(), "the idle session's {idle} is gone");
    let (_, listed) = http(addr, "GET", "/api/recordings", "text/plain", b"").await;
    let names: Vec<&str> = listed["recordings"]
        .as_array()
        .expect("a list")
        .iter()
        .filter_map(|r| r["name"].as_str())
        .collect();
    assert_eq!(names, [played.as_str()], "only the session that moved is listed");
}

/// The body of a GET, as bytes.
async fn download(addr: SocketAddr, path: &str) -> Vec<u8> {
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let mut stream = tokio::net::TcpStream::connect(addr).await.expect("connect");
    let head = format!("GET {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n");
    stream.write_all(head.as_bytes()).await.expect("write");
    let mut response = Vec::new();
    stream.read_to_end(&mut response).await.expect("read");
    let split = response
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .expect("HTTP response")
        + 4;
    let head = String::from_utf8_lossy(&response[..split]).to_lowercase();
    assert!(head.starts_with("http/1.1 200"), "{head}");
    assert!(head.contains("content-disposition: attachment"), "{head}");
    response[split..].to_vec()
}

#[test]
fn a_full_disk_is_a_clear_recording_error_not_a_hang() {
    let s = setup();
    let full = std::path::Path::new("/dev/full");
    if !full.exists() {
        eprintln!("no /dev/full here: skipped");
        return;
    }
    // /dev/full opens and refuses every write with ENOSPC, as a full disk does.
    let started = Instant::now();
    let e = Recording::create(
        full,
        &RecordingTarget::new("full"),
        &s,
        &RecordedLane::numbered(&[ControllerKind::Direct]),
    )
    .err()
    .expect("a full disk is an error");
    let text = e.to_string();
    assert!(text.contains("/dev/full") && text.contains("No space left"), "{text}");
    assert!(
        started.elapsed() < Duration::from_secs(6),
        "bounded by the flush timeout"
    );
}

/// Runs the binary with `args` under a file-size limit of `kib` KiB (`ulimit -f`, with SIGXFSZ
/// ignored so that writes past it fail with EFBIG, as on a full disk). POSIX `sh` counts the
/// limit in 512-byte blocks (bash alone in KiB).
fn under_file_limit(kib: u32, args: &[&str]) -> std::process::Command {
    let mut command = std::process::Command::new("sh");
    command
        .arg("-c")
        .arg(format!("trap '' XFSZ; ulimit -f {}; exec \"$0\" \"$@\"", 2 * kib))
        .arg(env!("CARGO_BIN_EXE_shared-control"))
        .args(args);
    command
}

/// A child process killed when the test ends, also when it fails (a server left running would
/// hold the test harness's output open).
struct KillOnDrop(std::process::Child);

impl Drop for KillOnDrop {
    fn drop(&mut self) {
        self.0.kill().ok();
        self.0.wait().ok();
    }
}

/// The size in KiB of a 5.1 s `run --record` of one lane: the arm's meshes (logged once, about
/// 2.6 MB) and about 100 steps. The disk-full tests set their limits from it, so that the disk
/// fills after the statics, during the steps.
fn short_recording_kib(dir: &std::path::Path) -> u32 {
    let file = dir.join("short.rrd");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_shared-control"))
        .args([
            "run",
            "--controller",
            "mpc",
            "--synth",
            "set1",
            "--duration",
            "5.1",
            "--record",
        ])
        .arg(&file)
        .output()
        .expect("run starts");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bytes = std::fs::metadata(&file).expect("recorded").len();
    u32::try_from(bytes / 1024).expect("a few MB")
}

#[test]
fn a_disk_that_fills_during_a_run_loses_the_recording_tail_only() {
    let dir = tempfile::tempdir().expect("temp dir");
    let short_kib = short_recording_kib(dir.path());
    // The 20 s run's file would be about 1.3 MB larger than the 5.1 s one's: it fills 150 KiB
    // after the short run's size, some 45 steps later.
    let limit_kib = short_kib + 150;
    let file = dir.path().join("full.rrd");
    let file_arg = file.to_str().expect("utf-8");
    let args = [
        "run",
        "--controller",
        "mpc",
        "--synth",
        "set1",
        "--duration",
        "20",
        "--record",
        file_arg,
        "--json",
    ];
    let o = under_file_limit(limit_kib, &args).output().expect("sh runs");
    // The episode ran to its end and its figures are printed; the failure is reported after.
    assert!(!o.status.success());
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).expect("the summary is printed");
    assert_eq!(summary["steps"], 400);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("the recording is incomplete") && stderr.contains(file_arg),
        "{stderr}"
    );
    // What was written before the disk filled stays: an RRD stream (its magic) of whole
    // flushes, the meshes and the steps up to the last whole flush.
    let bytes = std::fs::read(&file).expect("the file stays");
    let kib = bytes.len() / 1024;
    assert!(
        kib * 10 >= short_kib as usize * 9 && kib <= limit_kib as usize,
        "{kib} KiB written; the short run's file has {short_kib} KiB, the limit is {limit_kib} KiB"
    );
    assert_eq!(&bytes[..4], b"RRF2");
}

#[test]
fn a_disk_that_fills_while_serving_ends_the_recording_not_the_session() {
    use std::io::{Read, Write};
    let dir = tempfile::tempdir().expect("temp dir");
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .expect("free port")
        .port();
    let addr = format!("127.0.0.1:{port}");
    // A one-lane run's size: it fills within this two-lane session's first second, while the
    // second lane's meshes are written.
    let limit_kib = short_recording_kib(dir.path());
    let recordings = dir.path().join("recordings");
    std::fs::create_dir(&recordings).expect("recordings directory");
    let recordings = recordings.to_str().expect("utf-8");
    let mut server = KillOnDrop(
        under_file_limit(limit_kib, &["serve", "--addr", &addr, "--recordings", recordings])
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("serve starts"),
    );
    let request = |method: &str, path: &str, body: &str| -> Option<serde_json::Value> {
        let mut stream = std::net::TcpStream::connect(&addr).ok()?;
        stream.set_read_timeout(Some(Duration::from_secs(10))).ok()?;
        let head = format!(
            "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
            body.len()
        );
        stream.write_all(head.as_bytes()).ok()?;
        let mut response = String::new();
        stream.read_to_string(&mut response).ok()?;
        serde_json::from_str(response.split_once("\r\n\r\n")?.1).ok()
    };
    let deadline = Instant::now() + Duration::from_secs(20);
    while request("GET", "/api/controllers", "").is_none() {
        assert!(Instant::now() < deadline, "serve did not come up");
        std::thread::sleep(Duration::from_millis(100));
    }
    let spec = r#"{"lanes": ["drl", "mpc"], "source": {"kind": "trace", "id": "set1:0"}, "speed": 2}"#;
    let started = request("POST", "/api/sessions", spec).expect("session");
    let name = started["recording"].as_str().expect("recorded").to_owned();
    // It keeps playing well past the fill.
    std::thread::sleep(Duration::from_secs(4));
    let a = request("GET", "/api/sessions", "").expect("status")["ref_t"]
        .as_f64()
        .expect("t");
    std::thread::sleep(Duration::from_secs(1));
    let b = request("GET", "/api/sessions", "").expect("status")["ref_t"]
        .as_f64()
        .expect("t");
    assert!(b > a + 1.5, "the session goes on after the disk filled: {a} → {b}");
    let size = std::fs::metadata(std::path::Path::new(recordings).join(&name))
        .expect("file")
        .len();
    assert!(size > 0 && size <= u64::from(limit_kib) * 1024, "{size}");
    // The recorder learns of the failure at its next flush, which may wait out its 5 s timeout;
    // then the status says so.
    std::thread::sleep(Duration::from_secs(6));
    let status = request("GET", "/api/sessions", "").expect("status");
    let error = status["recording_error"].as_str().unwrap_or_default();
    assert!(error.contains("recording stopped at tick"), "{status}");
    // Ending the session whose recording failed does not hang: a new one starts at once.
    let live = r#"{"lanes": ["mpc"], "source": {"kind": "live"}}"#;
    let replaced = request("POST", "/api/sessions", live).expect("a new session starts");
    assert!(replaced["id"].as_u64() > started["id"].as_u64(), "{replaced}");
    server.0.kill().ok();
    let mut stderr = String::new();
    if let Some(mut e) = server.0.stderr.take() {
        e.read_to_string(&mut stderr).ok();
    }
    server.0.wait().ok();
    assert!(
        stderr.contains("recording stopped") && stderr.contains("File too large"),
        "{stderr}"
    );
}

#[test]
fn a_removed_recordings_directory_is_shown_as_a_failed_recording() {
    let dir = tempfile::tempdir().expect("temp dir");
    let store = RecordingStore::open(&dir.path().join("gone")).expect("store");
    let controllers = setup().controllers(&Default::default()).expect("shipped policy");
    let console = shared_control::api::Console::start_with(
        setup(),
        controllers,
        shared_control::config::embedded::URDF.to_owned(),
        ConsoleOptions {
            station: StationOptions {
                recordings: Some(store),
                ..StationOptions::default()
            },
            ..ConsoleOptions::default()
        },
    )
    .expect("console");
    // The directory goes away (the default session's file with it). Its recording may be
    // writing a file there as we remove it: try again until it is gone.
    let gone = dir.path().join("gone");
    let deadline = Instant::now() + Duration::from_secs(2);
    while let Err(e) = std::fs::remove_dir_all(&gone) {
        assert!(Instant::now() < deadline, "cannot remove {}: {e}", gone.display());
        std::thread::sleep(Duration::from_millis(20));
    }
    let mut frames = console.station().subscribe();
    let status = console
        .station()
        .start_session(serde_json::from_value(json!({ "lanes": ["mpc"], "source": { "kind": "live" } })).expect("spec"))
        .expect("the session runs without its recording");
    assert_eq!(status.recording, None);
    let error = status.recording_error.expect("the failure is in the status");
    assert!(
        error.contains("cannot create a recording") && error.contains("gone"),
        "{error}"
    );
    // And in every frame.
    let deadline = Instant::now() + Duration::from_secs(2);
    loop {
        assert!(Instant::now() < deadline, "no frame of the session");
        if let Ok(text) = frames.try_recv() {
            let frame: serde_json::Value = serde_json::from_str(&text).expect("JSON");
            if frame["type"] == "tick" && frame["session"]["id"] == status.id {
                assert_eq!(frame["session"]["recording_error"], error.as_str());
                break;
            }
        } else {
            std::thread::sleep(Duration::from_millis(10));
        }
    }
    console.shutdown();
}

/// Threads of process `pid` now.
fn threads_of(pid: u32) -> usize {
    std::fs::read_dir(format!("/proc/{pid}/task")).map_or(0, |d| d.count())
}

#[test]
fn two_hundred_sessions_leave_no_threads_behind() {
    use std::io::{BufRead, BufReader, Read, Write};
    let dir = tempfile::tempdir().expect("temp dir");
    let recordings = dir.path().to_str().expect("utf-8");
    let mut server = KillOnDrop(
        std::process::Command::new(env!("CARGO_BIN_EXE_shared-control"))
            .args(["serve", "--addr", "127.0.0.1:0", "--recordings", recordings])
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("serve starts"),
    );
    let mut stderr = BufReader::new(server.0.stderr.take().expect("stderr"));
    let mut line = String::new();
    let addr = loop {
        line.clear();
        assert!(
            stderr.read_line(&mut line).expect("read") > 0,
            "serve printed no address"
        );
        if let Some(rest) = line.split("console on http://").nth(1) {
            break rest.split('/').next().expect("address").to_owned();
        }
    };
    let post = |body: &str| {
        let mut stream = std::net::TcpStream::connect(&addr).expect("connect");
        let head = format!(
            "POST /api/sessions HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
            body.len()
        );
        stream.write_all(head.as_bytes()).expect("write");
        let mut response = String::new();
        stream.read_to_string(&mut response).expect("read");
        assert!(response.starts_with("HTTP/1.1 201"), "{response}");
    };
    let spec = r#"{"lanes": ["drl", "mpc"], "source": {"kind": "trace", "id": "set1:0"}}"#;
    post(spec);
    std::thread::sleep(Duration::from_secs(1));
    let one = threads_of(server.0.id());
    for _ in 0..200 {
        post(spec);
        std::thread::sleep(Duration::from_millis(20));
    }
    // The replaced sessions' threads end within a tick or two, their recordings' once flushed.
    std::thread::sleep(Duration::from_secs(3));
    let after = threads_of(server.0.id());
    drop(server);
    assert!(
        after <= one + 4,
        "{one} threads with one session, {after} after 200 more"
    );
}

#[test]
fn lanes_are_coloured_by_controller_and_told_apart_when_one_runs_twice() {
    use ControllerKind::{Drl, Mpc};
    let colours = lane_colours(&[Mpc, Drl, Mpc]);
    // MPC is green in whichever lane it runs, DRL blue.
    assert_eq!(colours[0], Mpc.colour());
    assert_eq!(colours[1], Drl.colour());
    assert_eq!(lane_colours(&[Drl, Mpc])[1], Mpc.colour());
    assert_eq!(Mpc.colour().hex(), "#2ca02c");
    // A second MPC lane is a lighter green: still green, not the first lane's.
    let [r, g, b] = colours[2].0;
    assert_ne!(colours[2], colours[0]);
    assert!(g > r && g > b, "{:?}", colours[2]);
    let every: Vec<_> = ControllerKind::ALL.iter().map(|k| k.colour()).collect();
    for (i, c) in every.iter().enumerate() {
        assert!(!every[..i].contains(c), "two controllers share {c:?}");
    }
    let named = RecordedLane::numbered(&[Mpc, Drl, Mpc]);
    let names: Vec<&str> = named.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["mpc", "drl", "mpc_2"]);
    assert_eq!(named[2].colour, colours[2]);
}

fn moment(state: &'static str, estop: bool, operator: Option<bool>, lanes: &[LaneMoment]) -> SessionMoment {
    SessionMoment {
        state,
        estop,
        operator_active: operator,
        lanes: lanes.to_vec(),
        unrecorded_ticks: 0,
    }
}

fn lane(held: bool, missed_ticks: u64, error: Option<&str>) -> LaneMoment {
    LaneMoment {
        held,
        missed_ticks,
        overruns: 0,
        error: error.map(str::to_owned),
    }
}

#[test]
fn a_sessions_events_are_its_changes() {
    let names = ["mpc".to_owned()];
    let mut events = SessionEvents::default();
    let texts = |events: Vec<shared_control::record::events::Event>| -> Vec<String> {
        events.into_iter().map(|e| e.text).collect()
    };
    // The first tick of a playing live session, its lane not moving yet: nothing to say.
    let start = moment("playing", false, Some(true), &[lane(true, 0, None)]);
    assert!(events.changes(0.0, &start, &names).is_empty());
    assert!(events.changes(0.05, &start, &names).is_empty(), "nothing changed");
    let moving = moment("playing", false, Some(true), &[lane(false, 0, None)]);
    assert_eq!(texts(events.changes(0.1, &moving, &names)), ["mpc: moving"]);
    // The operator lost: the lane is held.
    let lost = moment("playing", false, Some(false), &[lane(true, 0, None)]);
    assert_eq!(
        texts(events.changes(0.6, &lost, &names)),
        ["operator lost (no heartbeat): the arms hold", "mpc: held at rest"]
    );
    // Missed ticks are counted and reported at most once a second.
    let missing = moment("playing", false, Some(true), &[lane(false, 2, None)]);
    assert_eq!(
        texts(events.changes(0.7, &missing, &names)),
        [
            "operator back",
            "mpc: moving",
            "mpc: missed 2 tick(s) while busy with an earlier one (2 in all)"
        ]
    );
    let more = moment("playing", false, Some(true), &[lane(false, 5, None)]);
    assert!(events.changes(1.2, &more, &names).is_empty(), "within the second");
    let reported = events.changes(1.8, &more, &names);
    assert_eq!(
        texts(reported.clone()),
        ["mpc: missed 3 tick(s) while busy with an earlier one (5 in all)"]
    );
    assert_eq!(reported[0].level, Level::Warn);
    // An E-STOP stops the session; a failed link is an error.
    let stopped = moment(
        "stopped",
        true,
        Some(true),
        &[lane(true, 5, Some("the arm dropped the connection"))],
    );
    let last = events.changes(2.0, &stopped, &names);
    assert_eq!(
        texts(last.clone()),
        [
            "E-STOP: every arm is stopped and held",
            "the session is stopped",
            "mpc: held at rest",
            "mpc: the arm dropped the connection"
        ]
    );
    assert_eq!(last[0].level, Level::Error);
    assert_eq!(last[3].level, Level::Error);
    // A trace session has no operator to lose; its end is said.
    let mut trace = SessionEvents::default();
    let playing = moment("playing", false, None, &[lane(false, 0, None)]);
    assert!(trace.changes(0.0, &playing, &names).is_empty());
    let finished = moment("finished", false, None, &[lane(true, 0, None)]);
    assert_eq!(
        texts(trace.changes(9.0, &finished, &names)),
        ["the session's reference has ended: the arms hold", "mpc: held at rest"]
    );
}

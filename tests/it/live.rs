//! The live driver's playback: the transitions the API's commands and the metronome's ticks
//! make, without a clock or a thread.

use shared_control::live::{Playback, SessionState};

fn at(state: SessionState, ref_t: f64) -> Playback {
    Playback {
        state,
        speed: 1.0,
        ref_t,
        approaching: false,
    }
}

/// The same, with the reference on its way to the trace's point at `ref_t` (issue 37).
fn approaching(state: SessionState, ref_t: f64) -> Playback {
    Playback {
        approaching: true,
        ..at(state, ref_t)
    }
}

#[test]
fn a_trace_plays_to_its_end_finishes_and_starts_over_when_played_again() {
    let mut p = at(SessionState::Playing, 0.0);
    for _ in 0..3 {
        p.advance(0.5, Some(1.2));
    }
    assert_eq!(p, at(SessionState::Finished, 1.2), "clamped at the end");
    p.advance(0.5, Some(1.2));
    assert_eq!(p.ref_t, 1.2, "a finished trace does not move");
    p.play(Some(1.2));
    assert_eq!(
        p,
        approaching(SessionState::Playing, 0.0),
        "from the start, after the ramp back to it"
    );
}

#[test]
fn pause_and_seek_move_only_what_they_say() {
    let mut p = at(SessionState::Playing, 3.0);
    p.pause();
    assert_eq!(p, at(SessionState::Paused, 3.0));
    p.advance(0.05, Some(10.0));
    assert_eq!(p.ref_t, 3.0, "a paused trace holds");
    p.play(Some(10.0));
    assert_eq!(p, at(SessionState::Playing, 3.0), "resumes where it was");
    let mut finished = at(SessionState::Finished, 10.0);
    finished.seek(4.0);
    assert_eq!(
        finished,
        approaching(SessionState::Paused, 4.0),
        "a seek into a finished trace pauses there, and the reference moves to it at the speed limit"
    );
    let mut stopped = at(SessionState::Stopped, 2.0);
    stopped.pause();
    assert_eq!(
        stopped.state,
        SessionState::Stopped,
        "pause does not revive a stopped session"
    );
    // A live session's time runs while it plays, with no end.
    let mut live = at(SessionState::Playing, 0.0);
    live.advance(0.05, None);
    live.advance(0.05, None);
    assert!((live.ref_t - 0.1).abs() < 1e-12);
}

#[test]
fn session_commands_are_typed_at_the_edge_with_what_is_missing() {
    use shared_control::live::{CommandError, SessionCommand};
    assert_eq!(SessionCommand::parse("play", None, None), Ok(SessionCommand::Play));
    assert_eq!(
        SessionCommand::parse("seek", Some(2.5), None),
        Ok(SessionCommand::Seek { t: 2.5 })
    );
    assert_eq!(
        SessionCommand::parse("speed", None, Some(2.0)),
        Ok(SessionCommand::Speed { speed: 2.0 })
    );
    let missing = SessionCommand::parse("seek", None, Some(1.0)).expect_err("no t");
    assert_eq!(missing, CommandError::MissingField("seek", "t"));
    assert_eq!(missing.to_string(), "seek needs the field `t`");
    assert_eq!(SessionCommand::parse("jump", None, None), Err(CommandError::Unknown));
}

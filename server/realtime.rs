//! The control threads' scheduling: a console's metronome and lanes tick every 2 ms at 500 Hz,
//! beside an async runtime that serves a hundred viewers. On Linux they ask for the real-time
//! round-robin policy (`SCHED_RR`, as `ros2_control` and the UR driver run their loops), so that
//! a burst of websocket writes cannot delay a tick; where the process may not (no
//! `CAP_SYS_NICE`, another OS) they run at normal priority, and the console says so once.

use std::sync::Once;

/// The priority asked for: above every ordinary thread, below the kernel's own (1–99).
const PRIORITY: i32 = 20;

/// Whether the calling thread now runs under the real-time policy.
pub fn raise_current_thread() -> bool {
    let raised = raise();
    if !raised {
        static TOLD: Once = Once::new();
        TOLD.call_once(|| {
            tracing::info!(
                "control threads run at normal priority (the real-time policy needs CAP_SYS_NICE): ticks may be late under load"
            );
        });
    }
    raised
}

#[cfg(target_os = "linux")]
fn raise() -> bool {
    let param = libc::sched_param {
        sched_priority: PRIORITY,
    };
    // SAFETY: `pthread_self` names the calling thread, and `param` outlives the call.
    unsafe { libc::pthread_setschedparam(libc::pthread_self(), libc::SCHED_RR, &param) == 0 }
}

#[cfg(not(target_os = "linux"))]
fn raise() -> bool {
    false
}

//! Fuzzes the hand-trace parser, both formats, on any bytes: a trace or an error, never a
//! panic. An error says where (its message is never empty); a trace obeys the parser's promises
//! (at least two samples, finite, time strictly increasing, within the duration and sample
//! limits) and reads back exactly from its CSV.

#![no_main]

// The reference module's bounds (`guard`) check their numbers with these.
#[path = "../../server/checks.rs"]
#[allow(dead_code)]
mod checks;

#[path = "../../server/reference/mod.rs"]
#[allow(dead_code, unused_imports)]
mod reference;

use libfuzzer_sys::fuzz_target;
use reference::{MAX_TRACE_DURATION_S, MAX_TRACE_SAMPLES, Trace, TraceFormat};

fuzz_target!(|data: &[u8]| {
    for format in [TraceFormat::Csv, TraceFormat::Json] {
        match Trace::parse(data, format, "fuzz") {
            Err(e) => assert!(!e.to_string().is_empty()),
            Ok(trace) => {
                let samples = trace.samples();
                assert!(samples.len() >= 2 && samples.len() <= MAX_TRACE_SAMPLES);
                assert!(trace.duration() <= MAX_TRACE_DURATION_S);
                assert!(samples.windows(2).all(|w| w[1].t > w[0].t));
                assert!(samples.iter().all(|s| s.t.is_finite() && s.p.iter().all(|v| v.is_finite())));
                let again = Trace::parse(trace.to_csv().as_bytes(), TraceFormat::Csv, "fuzz")
                    .expect("a parsed trace's CSV parses");
                assert_eq!(again.samples(), samples);
            }
        }
    }
});

//! How far a websocket client's clock is from the server's, from the clock messages: the server
//! sends its time, the client answers with it and its own, and the answer's round trip bounds
//! the error (NTP's estimate, offset = client − (sent + rtt / 2), keeping the sample of the
//! shortest round trip). With it a stamped target's age is measured on one clock: the server's.

use std::time::{SystemTime, UNIX_EPOCH};

/// The server's clock (ms since the Unix epoch).
pub fn now_ms() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64() * 1e3)
}

/// The estimate so far.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClockOffset {
    /// Client clock minus server clock (ms).
    pub offset_ms: f64,
    /// The round trip of the sample it came from (ms): the offset is within half of it.
    pub rtt_ms: f64,
}

impl ClockOffset {
    /// The estimate after an answer received at `received_ms` to the clock message sent at
    /// `sent_ms` (server clock), which the client answered at `client_ms` (its clock); `None`
    /// for an answer that cannot be one (sent in the future, or numbers that are not finite).
    pub fn with_sample(estimate: Option<Self>, sent_ms: f64, client_ms: f64, received_ms: f64) -> Option<Self> {
        let rtt_ms = received_ms - sent_ms;
        if !(sent_ms.is_finite() && client_ms.is_finite() && rtt_ms.is_finite()) || rtt_ms < 0.0 {
            return estimate;
        }
        let sample = Self {
            offset_ms: client_ms - (sent_ms + rtt_ms / 2.0),
            rtt_ms,
        };
        Some(match estimate {
            Some(best) if best.rtt_ms <= sample.rtt_ms => best,
            _ => sample,
        })
    }

    /// How old (ms, server clock) a message stamped `sent_ms` on the client's clock is at
    /// `now_ms`, at most: the offset's uncertainty counts against it being stale.
    pub fn age_ms(&self, sent_ms: f64, now_ms: f64) -> f64 {
        now_ms - (sent_ms - self.offset_ms) - self.rtt_ms / 2.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shortest_round_trip_gives_the_offset_and_ages_are_on_the_servers_clock() {
        // The client's clock is 5 000 ms ahead; answers take 10 ms, then 2 ms each way.
        let first = ClockOffset::with_sample(None, 1000.0, 6010.0, 1020.0).expect("a sample");
        assert_eq!(
            first,
            ClockOffset {
                offset_ms: 5000.0,
                rtt_ms: 20.0
            }
        );
        let better = ClockOffset::with_sample(Some(first), 2000.0, 7002.0, 2004.0).expect("kept");
        assert_eq!(
            better,
            ClockOffset {
                offset_ms: 5000.0,
                rtt_ms: 4.0
            }
        );
        let worse = ClockOffset::with_sample(Some(better), 3000.0, 8050.0, 3100.0);
        assert_eq!(worse, Some(better), "a slower answer does not replace a faster one");
        assert_eq!(ClockOffset::with_sample(None, 3000.0, f64::NAN, 3001.0), None);
        // Sent at 9 800 on the client's clock = 4 800 on the server's: 200 ms old at 5 000,
        // 198 ms counting the uncertainty in its favour.
        assert_eq!(better.age_ms(9800.0, 5000.0), 198.0);
    }
}

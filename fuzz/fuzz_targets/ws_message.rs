//! Fuzzes the console's websocket message parser on any text: a message or an error that says
//! what is wrong, never a panic.

#![no_main]

#[path = "../../server/api/messages.rs"]
mod messages;

use libfuzzer_sys::fuzz_target;
use messages::ClientMessage;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        match ClientMessage::parse(text) {
            Ok(_) => {}
            Err(e) => assert!(e.starts_with("cannot understand the message")),
        }
    }
});

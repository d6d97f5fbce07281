//! Which sites may talk to the console. A browser page from another site must not drive it: a
//! request that changes something (any REST call but GET and HEAD, and the websocket) with an
//! `Origin` must come from the console's own origin. And a page must not reach it under a name
//! an attacker controls (DNS rebinding: `evil.example` resolved to 127.0.0.1 is same-origin
//! with itself): every request's `Host` must be an IP address, `localhost`, or a name the
//! server was told to answer to (`serve --allow-host`). Clients that are not browsers send no
//! `Origin` and are let through (the operator token guards what they may do).

use std::net::IpAddr;

use axum::http::{HeaderMap, header};

/// The names the console answers to besides IP addresses and `localhost`.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct SiteCheck {
    allowed_hosts: Vec<String>,
}

/// Why a request was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SiteError {
    #[error("a Host header is required")]
    NoHost,
    #[error(
        "the console does not answer to the name `{0}` (use its IP address or localhost, or start it with --allow-host {0})"
    )]
    UnknownHost(String),
    #[error(
        "requests that change the console are accepted from its own page only (Origin `{origin}` is not http://{host})"
    )]
    ForeignOrigin { origin: String, host: String },
}

/// `host` without its port: `[::1]:8080` → `::1`, `localhost:8080` → `localhost`.
fn host_name(host: &str) -> &str {
    if let Some(rest) = host.strip_prefix('[') {
        return rest.split(']').next().unwrap_or(rest);
    }
    match host.rsplit_once(':') {
        Some((name, port)) if port.bytes().all(|b| b.is_ascii_digit()) => name,
        _ => host,
    }
}

impl SiteCheck {
    /// Also answer to these host names (e.g. the machine's DNS name on a lab network).
    pub fn new(allowed_hosts: Vec<String>) -> Self {
        Self {
            allowed_hosts: allowed_hosts.into_iter().map(|h| h.to_ascii_lowercase()).collect(),
        }
    }

    fn host_allowed(&self, host: &str) -> bool {
        let name = host_name(host).to_ascii_lowercase();
        name.parse::<IpAddr>().is_ok() || name == "localhost" || self.allowed_hosts.contains(&name)
    }

    /// Checks a request's headers; `changes`: it may change the console (or is the websocket).
    pub fn check(&self, headers: &HeaderMap, changes: bool) -> Result<(), SiteError> {
        let host = headers
            .get(header::HOST)
            .and_then(|h| h.to_str().ok())
            .ok_or(SiteError::NoHost)?;
        if !self.host_allowed(host) {
            return Err(SiteError::UnknownHost(host_name(host).to_owned()));
        }
        if !changes {
            return Ok(());
        }
        let Some(origin) = headers.get(header::ORIGIN) else {
            return Ok(());
        };
        let origin = origin.to_str().unwrap_or("");
        let own = origin
            .strip_prefix("http://")
            .or_else(|| origin.strip_prefix("https://"))
            .is_some_and(|o| o.trim_end_matches('/').eq_ignore_ascii_case(host));
        if own {
            Ok(())
        } else {
            Err(SiteError::ForeignOrigin {
                origin: origin.to_owned(),
                host: host.to_owned(),
            })
        }
    }
}

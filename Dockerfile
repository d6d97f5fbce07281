# Build, then a slim image serving the console on port 8080 of the container. The defaults
# under urdf/ and the built front end under static/ are embedded in the binary.
#
# Listening on 0.0.0.0, the console requires the operator token: pass it as SHARED_CONTROL_TOKEN,
# or read the generated one from the container's log. Session recordings go to /data/recordings.
FROM rust:1.95-bookworm AS build
WORKDIR /src
COPY Cargo.toml Cargo.lock rustfmt.toml build.rs ./
COPY server server
COPY urdf urdf
COPY static static
COPY tests tests
# The line tables (for developers' backtraces: 350 MB of the binary's 380) stay in the build
# stage; the symbols go into the image, so a panic in the container's log still names its
# functions (32 MB).
RUN cargo build --release --locked --bin shared-control \
 && objcopy --strip-debug target/release/shared-control

FROM debian:bookworm-slim
RUN useradd --system --create-home --home-dir /data shared-control
COPY --from=build /src/target/release/shared-control /usr/local/bin/shared-control
USER shared-control
WORKDIR /data
VOLUME /data/recordings
EXPOSE 8080
ENTRYPOINT ["shared-control"]
CMD ["serve", "--addr", "0.0.0.0:8080", "--recordings", "/data/recordings"]

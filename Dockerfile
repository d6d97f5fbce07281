# Build, then a slim image whose default command runs one simulated episode (the README's first
# command). The defaults under urdf/ are embedded in the binary.
FROM rust:1.95-bookworm AS build
WORKDIR /src
COPY Cargo.toml Cargo.lock rustfmt.toml ./
COPY server server
COPY urdf urdf
COPY tests tests
RUN cargo build --release --locked --bin shared-control

FROM debian:bookworm-slim
COPY --from=build /src/target/release/shared-control /usr/local/bin/shared-control
ENTRYPOINT ["shared-control"]
CMD ["run", "--controller", "direct", "--synth", "set1", "--seed", "7"]

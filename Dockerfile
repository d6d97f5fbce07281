# Build, then a slim image serving the console (the README's first command) on port 8080. The
# defaults under urdf/ and the built front end under static/ are embedded in the binary.
FROM rust:1.95-bookworm AS build
WORKDIR /src
COPY Cargo.toml Cargo.lock rustfmt.toml build.rs ./
COPY server server
COPY urdf urdf
COPY static static
COPY tests tests
RUN cargo build --release --locked --bin shared-control

FROM debian:bookworm-slim
COPY --from=build /src/target/release/shared-control /usr/local/bin/shared-control
EXPOSE 8080
ENTRYPOINT ["shared-control"]
CMD ["serve", "--addr", "0.0.0.0:8080"]

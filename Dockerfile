# BOWConnect on Debian 12, built exactly as the README builds it: the one package list
# (deps/debian-packages.txt) through scripts/install-deps, then scripts/build.
FROM debian:bookworm
WORKDIR /opt/bowconnect
COPY deps/ deps/
COPY scripts/install-deps scripts/install-deps
RUN ./scripts/install-deps && rm -rf /var/lib/apt/lists/*
COPY . .
RUN ./scripts/build
# Until the server lands, the image validates and renders the default problem.
CMD ["./scripts/run"]

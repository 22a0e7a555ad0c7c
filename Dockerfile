# BOWConnect's server and studio, in two stages. Both install from the one package list
# (deps/debian-packages.txt) through scripts/install-deps, as the README's commands do.
#   docker build -t bowconnect .
#   docker run --rm -p 8080:8080 -p 8081:8081 bowconnect     # then open http://localhost:8080

# Build: compilers, headers and npm; the server alone (scripts/build bowconnect-server, as
# scripts/run builds it) and the studio's browser libraries.
FROM debian:bookworm AS build
WORKDIR /src
COPY deps/ deps/
COPY scripts/install-deps scripts/install-deps
RUN ./scripts/install-deps build && apt-get clean && rm -rf /var/lib/apt/lists/*
COPY . .
RUN ./scripts/build bowconnect-server && strip build/server/bowconnect-server

# Run: the runtime libraries, the server, the studio and the maps; nothing else.
FROM debian:bookworm-slim
WORKDIR /opt/bowconnect
COPY deps/ deps/
COPY scripts/install-deps scripts/install-deps
RUN ./scripts/install-deps runtime && apt-get clean && rm -rf /var/lib/apt/lists/*
COPY --from=build /src/build/server/bowconnect-server bin/
COPY --from=build /src/web/ web/
COPY maps/ maps/
# Every server flag is also an environment variable (bowconnect-server --help); arguments to
# `docker run IMAGE` go to the server (`... bowconnect --max-runs 16`). Behind another port
# mapping or a proxy, tell the studio where the streams are: -e BOWC_PUBLIC_WS_URL=ws://host:9001
ENV BOWC_HOST=0.0.0.0 BOWC_MAPS=/opt/bowconnect/maps BOWC_WEB=/opt/bowconnect/web
EXPOSE 8080 8081
USER nobody
HEALTHCHECK --interval=30s --timeout=5s \
  CMD curl -fsS "http://127.0.0.1:${BOWC_PORT:-8080}/api/health" >/dev/null || exit 1
ENTRYPOINT ["/opt/bowconnect/bin/bowconnect-server"]

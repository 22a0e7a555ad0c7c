# BOWConnect on Debian 12, built exactly as the README builds it: the one package list
# (deps/debian-packages.txt) through scripts/install-deps, then scripts/build.
FROM debian:bookworm
WORKDIR /opt/bowconnect
COPY deps/ deps/
COPY scripts/install-deps scripts/install-deps
RUN ./scripts/install-deps && rm -rf /var/lib/apt/lists/*
COPY . .
RUN ./scripts/build
# The server with the studio, reachable from outside the container:
#   docker run -p 8080:8080 -p 8081:8081 IMAGE   and open http://localhost:8080
ENV BOWC_HOST=0.0.0.0
EXPOSE 8080 8081
CMD ["./scripts/run"]

# Debian 12's Redis, the version the cluster tests run (7.0): the run store of compose.yaml.
FROM debian:bookworm-slim
RUN apt-get update && apt-get install -y --no-install-recommends redis-server && apt-get clean && rm -rf /var/lib/apt/lists/*
USER redis
# The run store holds what the replicas can publish again: no snapshots, no append-only file.
CMD ["redis-server", "--bind", "0.0.0.0", "--protected-mode", "no", "--save", "", "--appendonly", "no"]

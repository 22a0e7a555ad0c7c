# The server scaled out: HAProxy in front of N replicas that share their runs through Redis.
#   docker compose -f deploy/compose.yaml up --build --scale replica=3
# then open http://localhost:8080 (streams on 8081). deploy/cluster starts the same topology
# without Docker; deploy/README.md says what each part does.
services:
  redis:
    image: redis:7
    # The run store holds what the replicas can publish again: no snapshots.
    command: ["redis-server", "--save", "", "--appendonly", "no"]

  replica:
    build:
      context: ..
      dockerfile: Dockerfile
    image: bowconnect
    environment:
      BOWC_REDIS: redis:6379
      # Browsers reach the streams through the balancer, not a replica's own port.
      BOWC_PUBLIC_WS_URL: ws://localhost:8081
      # Each replica names itself HOSTNAME-PID, unique per container.
    depends_on: [redis]

  haproxy:
    image: haproxy:2.6
    volumes:
      - ./haproxy.cfg:/usr/local/etc/haproxy/haproxy.cfg:ro
    ports:
      - "8080:8080"
      - "8081:8081"
    depends_on: [replica]

# The server scaled out: HAProxy in front of N replicas that share their runs through Redis.
#   docker compose -f deploy/compose.yaml up --build --scale replica=3
# then open http://localhost:8080 (streams on 8081). Every image is Debian 12 with Debian's
# packages, the versions the tests run. deploy/cluster starts the same topology without
# Docker; deploy/README.md says what each part does.
services:
  redis:
    build:
      context: .
      dockerfile: redis.Dockerfile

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
    build:
      context: .
      dockerfile: haproxy.Dockerfile
    ports:
      - "8080:8080"
      - "8081:8081"
    depends_on: [replica]

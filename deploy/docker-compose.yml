# The local cluster of one run as containers, one service per agent, with the same flags
# argus-launch passes (tools/launch/main.cpp). Every service shares the host network (and
# IPC, for Fast DDS shared memory) so DDS discovery works as on loopback; the world writes
# results to ./runs/compose.
#   docker compose -f deploy/docker-compose.yml up --build
# For another run change SYSTEM, SEED and DOMAIN in the `x-run` list: all services share it.
x-run: &run [--scenario, deploy/scenarios/naish2001-straight.yaml, --system, slow, --seed, "1", --domain, "7",
             --profile, deploy/dds/loopback.xml, --timeout, "60", --log-level, info]

services:
  world:
    build: {context: .., dockerfile: deploy/Dockerfile}
    image: argus:latest
    network_mode: host
    ipc: host
    entrypoint: [argus-world, --out, runs/compose]
    command: *run
    volumes:
      - ../runs:/argus/runs
  tracker:
    image: argus:latest
    depends_on: [world]
    network_mode: host
    ipc: host
    entrypoint: [argus-tracker]
    command: *run
  coordinator:
    image: argus:latest
    depends_on: [world]
    network_mode: host
    ipc: host
    entrypoint: [argus-coordinator]
    command: *run
  sensor-S1:
    image: argus:latest
    depends_on: [world]
    network_mode: host
    ipc: host
    entrypoint: [argus-sensor, --id, S1]
    command: *run
  sensor-S2:
    image: argus:latest
    depends_on: [world]
    network_mode: host
    ipc: host
    entrypoint: [argus-sensor, --id, S2]
    command: *run
  sensor-S3:
    image: argus:latest
    depends_on: [world]
    network_mode: host
    ipc: host
    entrypoint: [argus-sensor, --id, S3]
    command: *run
  sensor-S4:
    image: argus:latest
    depends_on: [world]
    network_mode: host
    ipc: host
    entrypoint: [argus-sensor, --id, S4]
    command: *run
  fusion:
    image: argus:latest
    depends_on: [world]
    network_mode: host
    ipc: host
    entrypoint: [argus-fusion]
    command: *run

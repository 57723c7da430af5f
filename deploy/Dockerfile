# One image for every Argus agent: Debian 12 with the project's own dependency script, built
# with the project's own build script. The compose file runs one container per agent.
FROM debian:12
WORKDIR /argus
COPY . /argus
RUN ./tools/install-deps.sh && ./tools/build.sh -DBUILD_TESTING=OFF
ENV PATH=/argus/build/agents:/argus/build/tools:$PATH

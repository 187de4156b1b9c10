# ASU on a fresh Debian 12: the same setup and build scripts a user runs; the default command is
# the demo. Build from the repository root:  docker build -f docker/Dockerfile -t asu .
#                                     run:   docker run --rm -v "$PWD/out:/asu/out" asu
FROM debian:bookworm
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /asu
COPY scripts/setup.sh scripts/setup.sh
RUN scripts/setup.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN rm -rf catkin_ws/build catkin_ws/devel && scripts/build.sh
CMD ["scripts/demo.sh"]

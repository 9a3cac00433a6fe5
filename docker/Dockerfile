# syntax=docker/dockerfile:1
# alphanav for the Raspberry Pi (arm64) and laptops (amd64). The build stage
# runs the same scripts as CI; the runtime stage carries only the runtime
# libraries (no compilers, no headers) and runs as a non-root user.
ARG BASE=debian:bookworm-slim

FROM ${BASE} AS build
COPY scripts/install-deps.sh /src/scripts/install-deps.sh
RUN /src/scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . /src
WORKDIR /src
RUN rm -rf build && scripts/build.sh \
 && docker/stage-opencv-libs.sh build/alphanav /opt/alphanav-lib
# The tests that need no network namespace and no ../shared data (they skip it). An emulated
# build (docker/verify.sh ARCH=arm64, qemu-user) also leaves out the tests with more than one DDS
# participant: qemu-user 7.2 refuses setsockopt(IP_MULTICAST_IF), so Fast DDS cannot open its UDP
# output sockets there (a plain two-participant Fast DDS program never discovers its peer either).
ARG CTEST_EXCLUDE=interop_cyclone
RUN cd build && ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST ctest --output-on-failure -j2 -E "${CTEST_EXCLUDE}"

FROM ${BASE} AS runtime
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libgpiod2 libpng16-16 libzstd1 liblz4-1 \
 && rm -rf /var/lib/apt/lists/* \
 && groupadd --system gpio \
 && useradd --create-home --uid 1000 --groups gpio alphanav
# OpenCV core + imgproc and what they load (22 MB), staged by the build stage:
# apt's libopencv-core406 would bring Mesa and LLVM along (see stage-opencv-libs.sh).
COPY --from=build /opt/alphanav-lib/ /usr/local/lib/alphanav/
RUN echo /usr/local/lib/alphanav > /etc/ld.so.conf.d/alphanav.conf && ldconfig
COPY --from=build /src/build/alphanav /usr/local/bin/alphanav
COPY --from=build /src/params /opt/alphanav/params
USER alphanav
WORKDIR /home/alphanav
ENV ROS_DOMAIN_ID=0 ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET
ENTRYPOINT ["alphanav"]
CMD ["run", "/opt/alphanav/params/alphabot2.yaml"]

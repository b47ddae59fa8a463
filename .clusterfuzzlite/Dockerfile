# ClusterFuzzLite build image: the OSS-Fuzz C++ builder plus isect's Debian dependencies (those of
# scripts/deps.sh that the fuzz targets need), then the checkout at $SRC/isect.
FROM gcr.io/oss-fuzz-base/base-builder
RUN apt-get update && apt-get install -y --no-install-recommends cmake ninja-build pkg-config zip \
      libglm-dev libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev libcli11-dev libfmt-dev \
      libtomlplusplus-dev nlohmann-json3-dev libtinyobjloader-dev libopenimageio-dev libtbb-dev libembree-dev
COPY . $SRC/isect
WORKDIR $SRC/isect
COPY .clusterfuzzlite/build.sh $SRC/

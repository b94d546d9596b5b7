# Cross-build for a 64-bit Arm robot computer with Debian's cross compiler
# (apt-get install g++-aarch64-linux-gnu; tests run under qemu-aarch64 from qemu-user).
#   cmake -S . -B build-arm64 -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchain/aarch64-linux-gnu.cmake \
#         -DSIGHTLINE_CORE_ONLY=ON
# The core needs only Eigen (header-only: the host's copy serves) and GoogleTest, which is built
# from Debian's source package (/usr/src/googletest) for the target when no aarch64 copy exists.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

# Target libraries and headers come from the multiarch folders; header-only host packages
# (Eigen) are found in /usr as well.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /usr/lib/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# ctest and gtest_discover_tests run the test binaries through the emulator.
find_program(SIGHTLINE_QEMU_AARCH64 NAMES qemu-aarch64 qemu-aarch64-static)
if(SIGHTLINE_QEMU_AARCH64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${SIGHTLINE_QEMU_AARCH64} -L /usr/aarch64-linux-gnu)
endif()

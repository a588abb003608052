# 64-bit ARM boards (Jetson, Raspberry Pi 4/5, RK3588...). Debian: g++-aarch64-linux-gnu, qemu-user.
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(UBD_CROSS_TRIPLET aarch64-linux-gnu)
set(UBD_CROSS_QEMU qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/debian-cross.cmake)

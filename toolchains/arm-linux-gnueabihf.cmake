# 32-bit ARMv7 boards with NEON and hard float (Raspberry Pi 2/3 in 32-bit mode, i.MX6...).
# Debian: g++-arm-linux-gnueabihf, qemu-user.
set(CMAKE_SYSTEM_PROCESSOR armv7)
set(CMAKE_C_FLAGS_INIT "-march=armv7-a -mfpu=neon -mfloat-abi=hard")
set(CMAKE_CXX_FLAGS_INIT "-march=armv7-a -mfpu=neon -mfloat-abi=hard")
set(UBD_CROSS_TRIPLET arm-linux-gnueabihf)
set(UBD_CROSS_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/debian-cross.cmake)

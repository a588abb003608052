# What the board toolchain files share, for the GNU triplet UBD_CROSS_TRIPLET and the emulator
# UBD_CROSS_QEMU they set before including this file: Debian's cross gcc for the triplet, its
# libraries, headers and packages under /usr/<triplet> (programs stay the host's), and ctest
# running the target binaries under user-mode emulation.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${UBD_CROSS_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${UBD_CROSS_TRIPLET}-g++)
set(CMAKE_FIND_ROOT_PATH /usr/${UBD_CROSS_TRIPLET})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_CROSSCOMPILING_EMULATOR ${UBD_CROSS_QEMU};-L;/usr/${UBD_CROSS_TRIPLET})

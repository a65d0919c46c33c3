cmake_minimum_required(VERSION 3.18)
project(seepSph VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic)
# CI builds with warnings as errors (etc/build sets it where CI is set)
option(SEEPSPH_WARNINGS_AS_ERRORS "treat compiler warnings as errors" OFF)
if(SEEPSPH_WARNINGS_AS_ERRORS)
    add_compile_options(-Werror)
endif()
# etc/sanitizerTests: every library, application and test under ASan and UBSan
option(SEEPSPH_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SEEPSPH_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    # the fused pass's flattened visits exceed GCC's variable-tracking limit, which then tracks
    # them a second time without assignments: do so at once (reports keep their lines)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        add_compile_options(-fno-var-tracking-assignments)
    endif()
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
find_package(VTK 9 REQUIRED COMPONENTS IOXML CommonCore CommonDataModel)
find_package(GSL REQUIRED)
find_package(ZLIB REQUIRED) # the .vtp writer's compression (src/io/VtkWriter.C)
find_package(OpenMP REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# CTest's BUILD_TESTING (default ON) is declared before any find_package in src/: CGAL's config
# declares its own option BUILD_TESTING OFF, which would otherwise win on a fresh configure
include(CTest)

add_subdirectory(src)
add_subdirectory(applications)

if(BUILD_TESTING)
    add_subdirectory(tests)
endif()

# An engine developer's project, outside the dembench tree: it finds an
# installed dembench, implements dembench::Engine and runs dembench's
# conformance suite on it. Build it against an install:
#   cmake --install BUILD --prefix PREFIX
#   cmake -S examples/engine_plugin -B plugin-build -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build plugin-build && plugin-build/engine_plugin
# (CTest install.example_engine_plugin does exactly this.)
cmake_minimum_required(VERSION 3.25)
project(engine_plugin LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(dembench 0.1 REQUIRED)

add_executable(engine_plugin main.cpp)
# dembench::adapters for the registry (and the reference engine this example
# wraps), dembench::conformance for the suite.
target_link_libraries(engine_plugin PRIVATE dembench::adapters dembench::conformance)
target_compile_definitions(engine_plugin PRIVATE DEMBENCH_DATA_DIR="${dembench_DATA_DIR}")

# A project of someone else's: it finds the installed arcverify and calls the certified
# reference on the paper's example (tests/install/install_consumer.cmake builds and runs it).
cmake_minimum_required(VERSION 3.25)
project(arcverify_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(arcverify 0.3 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE arcverify::solver)

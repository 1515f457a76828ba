# A small SystemC platform of its own that takes bumpsim's vector rotation unit from the
# installed package (cmake --install; find_package(bumpsim)) and drives it through its socket.
cmake_minimum_required(VERSION 3.25)
project(bumpsim_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(bumpsim 0.1 REQUIRED)

add_executable(embed_vru embed_vru.cpp)
target_link_libraries(embed_vru PRIVATE bumpsim::tlm)

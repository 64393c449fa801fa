file(GLOB focal_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(focal_app ${focal_app_sources})
set_target_properties(focal_app PROPERTIES OUTPUT_NAME focal)
target_link_libraries(focal_app PRIVATE focal CLI11::CLI11)
focal_set_warnings(focal_app)
# CLI11 is header-only and costs ~6 s of compile per file that includes it: parsed once
target_precompile_headers(focal_app PRIVATE <CLI/CLI.hpp>)

# frame-parallel `focal animate` over MPI ranks: one binary, MPI when found (top-level
# CMakeLists.txt); it still runs as a single process without mpirun
if(MPI_CXX_FOUND)
  target_link_libraries(focal_app PRIVATE MPI::MPI_CXX)
  target_compile_definitions(focal_app PRIVATE FOCAL_HAS_MPI=1)
endif()

# focal view: GLFW + Dear ImGui live here only, never in the library (docs/conventions.md "Layout").
# Debian's libimgui-dev compiles the GLFW and OpenGL 3 backends into libimgui.a.
if(FOCAL_BUILD_VIEWER)
  find_package(glfw3 3.3 REQUIRED)
  find_package(Threads REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  if(NOT TARGET PkgConfig::EPOXY)
    pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
  endif()
  file(GLOB focal_viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
  target_sources(focal_app PRIVATE ${focal_viewer_sources})
  target_link_libraries(focal_app PRIVATE glfw PkgConfig::IMGUI PkgConfig::EPOXY Threads::Threads ${CMAKE_DL_LIBS})
  target_compile_definitions(focal_app PRIVATE FOCAL_HAS_VIEWER=1)
endif()

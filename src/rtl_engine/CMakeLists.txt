# The engine "rtl" (docs/rtl.md): rheo_top Verilated into its own library
# (generated code is not held to rheo_options), the engine in rheo.
include(${PROJECT_SOURCE_DIR}/cmake/Rtl.cmake)
file(GLOB RHEO_RTL_SOURCES CONFIGURE_DEPENDS ${RHEO_RTL_DIR}/*.v)
add_library(rheo_rtl_model STATIC)
verilate(rheo_rtl_model PREFIX Vrheo_top TOP_MODULE rheo_top SOURCES ${RHEO_RTL_SOURCES}
         VERILATOR_ARGS ${RHEO_VERILATOR_ARGS})
set_target_properties(rheo_rtl_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_sources(rheo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/rtl_engine.cpp)
target_link_libraries(rheo PRIVATE rheo_rtl_model)
target_include_directories(rheo SYSTEM PRIVATE ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_compile_definitions(rheo PRIVATE RHEO_HAVE_RTL=1)

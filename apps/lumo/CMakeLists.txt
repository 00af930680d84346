file(GLOB lumo_app_sources CONFIGURE_DEPENDS *.cpp)
add_executable(lumo ${lumo_app_sources})
target_link_libraries(lumo PRIVATE lumo::image lumo::core CLI11::CLI11 lumo_options)

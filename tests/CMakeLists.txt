add_subdirectory(petri)
add_subdirectory(fuzzy)
add_subdirectory(navigation)

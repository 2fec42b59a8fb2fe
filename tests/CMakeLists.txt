add_subdirectory(petri)
add_subdirectory(fuzzy)

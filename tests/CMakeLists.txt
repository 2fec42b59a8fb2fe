add_subdirectory(petri)

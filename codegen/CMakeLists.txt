add_subdirectory(header)

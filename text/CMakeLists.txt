# Wording for text the user typed that every layer needs: "did you mean ..." suggestions by edit
# distance, name lists. No dependencies, so the loader, the figures and the CLI can share it.
add_library(slungsim_text STATIC ${CMAKE_CURRENT_SOURCE_DIR}/Suggestions.cpp)
target_include_directories(slungsim_text PUBLIC ${PROJECT_SOURCE_DIR})

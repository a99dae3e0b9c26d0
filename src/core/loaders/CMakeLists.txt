# Owned by the loaders work (issue 4). Until it lands this library holds only the interface.
add_library(unilight_loaders STATIC loaders_placeholder.cpp)
target_link_libraries(unilight_loaders PUBLIC unilight_core)

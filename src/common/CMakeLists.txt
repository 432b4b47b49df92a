# The error style shared by every library outside the core: Result<T> (header only).
add_library(tmbs_common INTERFACE)
add_library(tmbs::common ALIAS tmbs_common)
target_include_directories(tmbs_common INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_compile_features(tmbs_common INTERFACE cxx_std_20)

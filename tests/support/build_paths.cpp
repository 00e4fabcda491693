// Paths compiled in by CMake (tests/CMakeLists.txt): fallbacks for the
// GW_SHARED_DATA / GW_SOURCE_DIR environment variables, which ctest does not
// always pass (gtest_discover_tests keeps only the first ENVIRONMENT entry).
// Compiled without the precompiled header so its definitions stay local.
namespace gw::test {
extern const char* const kSharedDataDefault;
extern const char* const kSourceDirDefault;
#ifdef GW_SHARED_DATA_DEFAULT
const char* const kSharedDataDefault = GW_SHARED_DATA_DEFAULT;
#else
const char* const kSharedDataDefault = "";
#endif
#ifdef GW_SOURCE_DIR_DEFAULT
const char* const kSourceDirDefault = GW_SOURCE_DIR_DEFAULT;
#else
const char* const kSourceDirDefault = ".";
#endif
}  // namespace gw::test

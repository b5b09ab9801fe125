#pragma once
// NURBSD_UNDER_ASAN is defined where AddressSanitizer is on, for the few assertions (memory, wall-time
// figures) that hold only without it: gcc says __SANITIZE_ADDRESS__, clang __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define NURBSD_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NURBSD_UNDER_ASAN 1
#endif
#endif

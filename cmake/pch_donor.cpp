// Empty: the source of the targets that only build a precompiled header
// (cmake/build_speed.cmake).

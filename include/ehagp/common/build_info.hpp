#pragma once
// The build this library is: the project's version and `git describe --always
// --dirty` of the source tree when CMake configured it ("unknown" without git).

namespace ehagp {

const char* build_version() noexcept;
const char* build_git_describe() noexcept;

}  // namespace ehagp

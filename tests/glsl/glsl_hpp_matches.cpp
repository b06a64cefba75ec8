// tests/glsl/glsl_hpp_matches.cpp — dualq::glsl_source (dualq/glsl.hpp) is the text of
// include/dualq/glsl/dualq.glsl byte for byte, and that text is ASCII (GLSL 3.30 and ESSL 3.00
// accept nothing else). Exit 0 only then. Regenerate the header with the target dualq_glsl_hpp.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include <dualq/glsl.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: glsl_hpp_matches include/dualq/glsl/dualq.glsl\n");
    return 2;
  }
  std::ifstream file(argv[1], std::ios::binary);
  if (!file) {
    std::fprintf(stderr, "cannot read %s\n", argv[1]);
    return 1;
  }
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::size_t embedded = sizeof(dualq::glsl_source) - 1;
  if (text.size() != embedded || std::memcmp(text.data(), dualq::glsl_source, embedded) != 0) {
    std::fprintf(stderr,
                 "dualq/glsl.hpp (%zu bytes) differs from %s (%zu bytes): "
                 "cmake --build <dir> --target dualq_glsl_hpp\n",
                 embedded, argv[1], text.size());
    return 1;
  }
  for (std::size_t i = 0; i < text.size(); ++i)
    if (static_cast<unsigned char>(text[i]) > 127) {
      std::fprintf(stderr, "%s: byte %zu is not ASCII\n", argv[1], i);
      return 1;
    }
  std::printf("dualq/glsl.hpp holds the %zu ASCII bytes of %s\n", embedded, argv[1]);
  return 0;
}

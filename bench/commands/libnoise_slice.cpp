// The libnoise baseline of bench/commands/run: what a libnoise user writes to get an fBm slice
// into a file, timed end to end like `proctex noise`. module::Perlin (6 octaves, lacunarity 2,
// persistence 0.5, the best quality: quintic fade, as proctex's) over a width x height slice of
// z = 0, one thread, written as a float32 NumPy file.
// Usage: libnoise_slice WIDTH HEIGHT FREQUENCY OUT.npy
#include <noise.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: libnoise_slice WIDTH HEIGHT FREQUENCY OUT.npy\n");
    return 2;
  }
  const int width = std::atoi(argv[1]), height = std::atoi(argv[2]);
  const double frequency = std::atof(argv[3]);
  noise::module::Perlin perlin;
  perlin.SetOctaveCount(6);
  perlin.SetLacunarity(2.0);
  perlin.SetPersistence(0.5);
  perlin.SetNoiseQuality(noise::QUALITY_BEST);
  std::vector<float> values(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  const double step = frequency / width;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      values[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i)] =
          static_cast<float>(perlin.GetValue((i + 0.5) * step, (height - j - 0.5) * step, 0.0));
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(height) + ", " +
                       std::to_string(width) + "), }";
  header.append(63 - (10 + header.size()) % 64, ' ');
  header += '\n';
  std::FILE* out = std::fopen(argv[4], "wb");
  if (!out) return 1;
  const unsigned char preamble[10] = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, static_cast<unsigned char>(header.size() & 0xff),
                                      static_cast<unsigned char>(header.size() >> 8)};
  std::fwrite(preamble, 1, sizeof preamble, out);
  std::fwrite(header.data(), 1, header.size(), out);
  std::fwrite(values.data(), sizeof(float), values.size(), out);
  return std::fclose(out) == 0 ? 0 : 1;
}

// Writes the seed corpora committed in fuzz/corpus/<target>/ (run by hand once:
// build-asan/fuzz/tutrace-fuzz-seeds fuzz/corpus). Small valid inputs of every kind each
// target reads, so the fuzzers start from deep inside the parsers.
#include <stb_image_write.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tutrace/pipeline.h"
#include "tutrace/project_file.h"
#include "tutrace/shape_json.h"

namespace {

namespace fs = std::filesystem;

void put(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// stb_image_write callback: appends to a std::string.
void append(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

// A w x h image with `channels` channels: a disc, alpha ramp when there is alpha.
std::vector<unsigned char> disc(int w, int h, int channels) {
  std::vector<unsigned char> px(static_cast<std::size_t>(w * h * channels));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int dx = 2 * x - w, dy = 2 * y - h;
      const bool on = dx * dx + dy * dy < w * h / 2;
      for (int c = 0; c < channels; ++c) {
        const bool alpha = (channels == 2 || channels == 4) && c == channels - 1;
        px[static_cast<std::size_t>((y * w + x) * channels + c)] =
            static_cast<unsigned char>(alpha ? (on ? 255 : x * 255 / w) : (on ? 200 + 20 * c : 10));
      }
    }
  return px;
}

void maskSeeds(const fs::path& dir) {
  fs::create_directories(dir);
  stbi_write_png_compression_level = 1;
  int k = 0;
  for (int channels = 1; channels <= 4; ++channels)
    for (int size : {1, 5, 12}) {
      const std::vector<unsigned char> px = disc(size, size + 1, channels);
      const char mode = static_cast<char>((k++ % 4) | (32 << 2));  // every channel mode, threshold 0.5
      std::string png(1, mode), bmp(1, mode), tga(1, mode), jpg(1, mode);
      stbi_write_png_to_func(append, &png, size, size + 1, channels, px.data(), size * channels);
      stbi_write_bmp_to_func(append, &bmp, size, size + 1, channels, px.data());
      stbi_write_tga_to_func(append, &tga, size, size + 1, channels, px.data());
      stbi_write_jpg_to_func(append, &jpg, size, size + 1, channels, px.data(), 80);
      const std::string stem = std::to_string(channels) + "c_" + std::to_string(size);
      put(dir / (stem + ".png"), png);
      put(dir / (stem + ".bmp"), bmp);
      put(dir / (stem + ".tga"), tga);
      put(dir / (stem + ".jpg"), jpg);
    }
  put(dir / "gray.pgm", std::string(1, '\x83') + "P5\n4 3\n255\n" + std::string("\0\xff\xff\0\0\xff\xff\0\0\xff\xff\0", 12));
  put(dir / "rgb.ppm", std::string(1, '\x80') + "P6\n2 2\n255\n" + std::string(12, '\x90'));
  put(dir / "gray16.pgm", std::string(1, '\x80') + "P5\n2 1\n65535\n" + std::string("\xff\xff\0\0", 4));
}

void nameSeeds(const fs::path& dir) {
  fs::create_directories(dir);
  put(dir / "folder", "shots/a\nm.0001.png\nm.0002.png\nm.0004.png\n.m.0003.png\nnotes.txt\n");
  put(dir / "pattern", "shots/a.%04d.png\na.1001.png\na.1002.png\na.01003.png\nb.1001.png\na.x.png\n");
  put(dir / "unnumbered", "dir\nbeta.png\nalpha.PNG\nalpha10.jpg\nalpha9.jpeg\nx.tga\n");
  put(dir / "nine_ten", "d\nshot_v2_9.png\nshot_v2_10.png\nshot_v2_11.bmp\n");
  put(dir / "duplicate", "d\ns.1.png\ns.01.png\n");
  put(dir / "percent", "d/%%x%d.png\n%x1.png\n%x3.png\n");
  put(dir / "signed", "d\nshot.-003.png\nshot.-001.png\nshot.0001.png\nshot-0002.png\n");
  put(dir / "signed_pattern", "d/shot.%04d.png\nshot.-002.png\nshot.0000.png\nshot.-02.png\nshot--001.png\n");
  put(dir / "long_number", "d\n0.png\n99999999999999999999.png\n");
}

void jsonSeeds(const fs::path& dir) {
  fs::create_directories(dir);
  tutrace::AnimatedShape shape;
  shape.width = 64;
  shape.height = 48;
  shape.source_first_frame = 1001;
  shape.first_frame = 0;
  shape.last_frame = 9;
  shape.keyframes = {{0, {{1, 1}, {10, 1}, {10, 8}, {1, 8}}}, {9, {{3, 1}, {12, 1.5}, {12, 8}, {3, 8.25}}}};
  shape.params = {{"d_max", 20}, {"theta_kf", 3}};
  put(dir / "shape.json", tutrace::shapeToJson(shape));
  put(dir / "minimal.json",
      R"({"format":"tutrace-shape","version":1,"width":1,"height":1,"pixel_aspect":1,"fps":24,)"
      R"("source_first_frame":0,"first_frame":0,"last_frame":0,"closed":true,"vertex_count":0,)"
      R"("keyframes":[{"frame":0,"points":[]}]})");
}

void contourSeeds(const fs::path& dir) {
  fs::create_directories(dir);
  // width-1, height-1, d_max, err_max, then two 8 x 8 masks (one byte per row).
  put(dir / "square", std::string("\x07\x07\xa0\x60", 4) + std::string("\x00\x3c\x3c\x3c\x3c\x00\x00\x00", 8) +
                          std::string("\x00\x78\x78\x78\x78\x00\x00\x00", 8));
  put(dir / "saddle", std::string("\x07\x07\x20\x20", 4) + std::string("\x00\x06\x06\x18\x18\x00\x42\x00", 8) +
                          std::string("\x00\x0c\x0c\x30\x30\x00\x81\x00", 8));
  put(dir / "ring", std::string("\x07\x07\xff\x10", 4) + std::string("\x7e\x42\x5a\x5a\x42\x7e\x00\x00", 8) +
                        std::string("\x7e\x7e\x66\x66\x7e\x7e\x00\x00", 8));
  put(dir / "pixel", std::string("\x00\x00\x10\x10\x01\x01", 6));
}

void projectSeeds(const fs::path& dir) {
  fs::create_directories(dir);
  tutrace::Project project;
  project.input = "shots/a.%04d.png";
  put(dir / "defaults.tutrace", tutrace::projectToJson(project));
  project.params = tutrace::productDefaults(854, 480);
  project.pins.push_back({3, 10, {120.5, 64.25}, {118.0, 63.0}, false});
  project.added_keyframes = {4};
  project.deleted_keyframes = {7};
  put(dir / "pinned.tutrace", tutrace::projectToJson(project));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: tutrace-fuzz-seeds CORPUS_DIR\n");
    return 2;
  }
  const fs::path root(argv[1]);
  maskSeeds(root / "fuzz_mask_decode");
  nameSeeds(root / "fuzz_sequence_names");
  jsonSeeds(root / "fuzz_shape_json");
  contourSeeds(root / "fuzz_contour");
  projectSeeds(root / "fuzz_project_file");
  return 0;
}

// Decoding plate (backdrop) frames to RGBA8 for the viewport, off the UI thread.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace tutrace::app {

// False when the file cannot be decoded; 16-bit and grey images become RGBA8.
bool loadPlateImage(const std::string& path, std::vector<std::uint8_t>* rgba, int* width, int* height);

struct PlateImage {
  int frame = -1;  // the request's tag
  std::vector<std::uint8_t> rgba;
  int width = 0, height = 0;
  bool ok = false;
};

// One long-lived thread decodes the latest requested frame (a photo takes several
// milliseconds, too long for the UI thread while scrubbing); older requests are dropped.
class PlateDecoder {
 public:
  PlateDecoder();
  ~PlateDecoder();
  PlateDecoder(const PlateDecoder&) = delete;
  PlateDecoder& operator=(const PlateDecoder&) = delete;

  void request(const std::string& path, int frame);  // replaces a pending request
  std::optional<PlateImage> take();                   // the newest decoded image, once
  void clear();                                       // drops pending work and results (waits for a decode)
  bool busy() const;                                  // a request pending or decoding
  void waitIdle() const;

 private:
  void loop();
  mutable std::mutex mutex_;
  mutable std::condition_variable wake_, idle_;
  std::optional<std::pair<std::string, int>> pending_;
  std::optional<PlateImage> done_;
  bool decoding_ = false;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace tutrace::app

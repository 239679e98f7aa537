// Plate decoding through stb_image (libstb), the same decoder the core uses.
#include "editor/plate_image.h"

#include <utility>

#include <stb_image.h>

namespace tutrace::app {

bool loadPlateImage(const std::string& path, std::vector<std::uint8_t>* rgba, int* width, int* height) {
  int channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), width, height, &channels, 4);
  if (!data) return false;
  rgba->assign(data, data + static_cast<std::size_t>(*width) * static_cast<std::size_t>(*height) * 4);
  stbi_image_free(data);
  return true;
}

PlateDecoder::PlateDecoder() : thread_([this] { loop(); }) {}

PlateDecoder::~PlateDecoder() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void PlateDecoder::request(const std::string& path, int frame) {
  {
    std::lock_guard lock(mutex_);
    pending_ = {{path, frame}};
  }
  wake_.notify_all();
}

std::optional<PlateImage> PlateDecoder::take() {
  std::lock_guard lock(mutex_);
  return std::exchange(done_, std::nullopt);
}

void PlateDecoder::clear() {
  std::unique_lock lock(mutex_);
  pending_.reset();
  idle_.wait(lock, [&] { return !decoding_; });
  done_.reset();
}

bool PlateDecoder::busy() const {
  std::lock_guard lock(mutex_);
  return decoding_ || pending_.has_value();
}

void PlateDecoder::waitIdle() const {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return !decoding_ && !pending_; });
}

void PlateDecoder::loop() {
  for (;;) {
    std::pair<std::string, int> job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      job = std::move(*pending_);
      pending_.reset();
      decoding_ = true;
    }
    PlateImage image;
    image.frame = job.second;
    image.ok = loadPlateImage(job.first, &image.rgba, &image.width, &image.height);
    {
      std::lock_guard lock(mutex_);
      done_ = std::move(image);
      decoding_ = false;
    }
    idle_.notify_all();
  }
}

}  // namespace tutrace::app

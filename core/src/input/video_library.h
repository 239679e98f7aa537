// Private to the video input: FFmpeg's functions, opened on first use. Linked with the
// program instead, FFmpeg's libraries and the hundred-odd they need would load with
// every run (some 50 ms of start-up, ten times all else the loader does), image
// sequences included.
#pragma once

#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace tutrace::detail {

// Every FFmpeg function the video input calls.
#define TUTRACE_VIDEO_FUNCTIONS(X)                                                                               \
  X(av_dict_free) X(av_dict_set_int) X(av_find_best_stream) X(av_frame_alloc) X(av_frame_free)                   \
  X(av_frame_get_buffer) X(av_frame_unref) X(av_free) X(av_freep) X(av_log_set_level) X(av_malloc)              \
  X(av_packet_alloc) X(av_packet_free) X(av_packet_unref) X(av_pix_fmt_desc_get) X(av_read_frame)                \
  X(av_read_image_line2) X(av_strerror) X(avcodec_alloc_context3) X(avcodec_find_decoder)                        \
  X(avcodec_free_context) X(avcodec_get_name) X(avcodec_open2) X(avcodec_parameters_to_context)                  \
  X(avcodec_receive_frame) X(avcodec_send_packet) X(avformat_alloc_context) X(avformat_close_input)              \
  X(avformat_find_stream_info) X(avformat_open_input) X(avio_alloc_context) X(avio_context_free)                 \
  X(sws_freeContext) X(sws_getContext) X(sws_scale)

struct VideoLibrary {
#define TUTRACE_VIDEO_POINTER(name) decltype(&::name) name = nullptr;
  TUTRACE_VIDEO_FUNCTIONS(TUTRACE_VIDEO_POINTER)
#undef TUTRACE_VIDEO_POINTER
};

// The functions of the FFmpeg versions the core was built against (the same major
// versions), opened once for the process. Throws Error(BadInput) naming `path` when
// they cannot be: a video cannot be read without them.
const VideoLibrary& videoLibrary(const std::string& path);

}  // namespace tutrace::detail

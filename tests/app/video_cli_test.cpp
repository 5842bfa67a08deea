// render --out NAME.mp4|.mkv|.webm|.gif|.webp as a user runs it, checked by
// the peers a user would check with: ffprobe (Debian's ffmpeg) counts the
// frames and reads the rate; GIF's loop extension and WebP's ANIM/ANMF chunks
// are read from the bytes (FFmpeg 5.1 does not decode animated WebP). Bad
// input: an unknown extension, an odd size, {frame}, --shard, no ffmpeg, an
// encoder it lacks, an encoder that dies: a message, the exit status, and
// nothing half-written.
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/image/image_compare.hpp"
#include "engine/image/png_io.hpp"
#include "tests/app/cli_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::runSkinview;
using skinview::testing::sharedModel;
using skinview::testing::skinviewPath;

namespace {

struct Probe {
  std::string codec;
  std::string rate;  // "30/1"
  int frames = -1;
};

// ffprobe's codec, frame rate and decoded frame count of the first video stream.
Probe probe(const std::string& file) {
  const ProcessResult r = runProcess({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                                      "-show_entries", "stream=codec_name,r_frame_rate,nb_read_frames", "-of", "json", file});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  Probe p;
  if (r.exitCode != 0) return p;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& s = j.at("streams").at(0);
  p.codec = s.value("codec_name", "");
  p.rate = s.value("r_frame_rate", "");
  p.frames = std::stoi(s.value("nb_read_frames", "-1"));
  return p;
}

std::string bytesOf(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

size_t count(const std::string& haystack, const std::string& needle) {
  size_t n = 0;
  for (size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename().string());
  return out;
}

}  // namespace

// The issue's own check: CesiumMan's two-second walk is 60 frames at 30 fps.
TEST(VideoCli, Mp4OfTheWalkHasExactlyThePlannedFramesAtTheRate) {
  const std::string dir = freshOutputDir("video-mp4");
  const ProcessResult r = runSkinview({"render", sharedModel("CesiumMan/CesiumMan.gltf"), "--duration", "2", "--size",
                                       "320x240", "--out", dir + "/walk.mp4"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.out, "wrote frames 0..59 to " + dir + "/walk.mp4 as H.264 in MP4 at 30 fps");
  const Probe p = probe(dir + "/walk.mp4");
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.rate, "30/1");
  EXPECT_EQ(p.frames, 60);
  const ProcessResult slow = runSkinview({"render", "--duration", "1", "--fps", "24", "--size", "160x120", "--out", dir + "/arm.mkv"});
  ASSERT_EQ(slow.exitCode, 0) << slow.err;
  const Probe mkv = probe(dir + "/arm.mkv");
  EXPECT_EQ(mkv.codec, "h264");
  EXPECT_EQ(mkv.rate, "24/1");
  EXPECT_EQ(mkv.frames, 24);
  const ProcessResult vp9 = runSkinview({"render", "--frames", "0:9", "--size", "160x120", "--out", dir + "/arm.webm"});
  ASSERT_EQ(vp9.exitCode, 0) << vp9.err;
  const Probe webm = probe(dir + "/arm.webm");
  EXPECT_EQ(webm.codec, "vp9");
  EXPECT_EQ(webm.frames, 10);
  // Ordinary permissions, no temporary left beside them.
  struct stat st {};
  ASSERT_EQ(::stat((dir + "/walk.mp4").c_str(), &st), 0);
  EXPECT_NE(st.st_mode & 0044, 0u) << "readable by others, as the umask allows";
  for (const std::string& name : filesIn(dir)) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
}

// A turntable GIF loops (NETSCAPE2.0, loop count 0) over its 72 frames; an
// animated WebP loops (ANIM, loop count 0) over one ANMF chunk per frame.
TEST(VideoCli, GifAndWebpAreLoopingAnimations) {
  const std::string dir = freshOutputDir("video-gif-webp");
  const ProcessResult gif = runSkinview({"render", "--turntable", "72", "--size", "160x120", "--out", dir + "/turn.gif"});
  ASSERT_EQ(gif.exitCode, 0) << gif.err;
  const std::string g = bytesOf(dir + "/turn.gif");
  const size_t loop = g.find("NETSCAPE2.0");
  ASSERT_NE(loop, std::string::npos) << "a looping GIF";
  EXPECT_EQ(g.substr(loop + 11, 5), std::string("\x03\x01\x00\x00\x00", 5)) << "loop count 0: forever";
  EXPECT_EQ(probe(dir + "/turn.gif").frames, 72);
  const ProcessResult webp = runSkinview({"render", "--duration", "1", "--size", "160x120", "--out", dir + "/flex.webp"});
  ASSERT_EQ(webp.exitCode, 0) << webp.err;
  const std::string w = bytesOf(dir + "/flex.webp");
  ASSERT_EQ(w.substr(0, 4), "RIFF");
  ASSERT_EQ(w.substr(8, 8), "WEBPVP8X");
  const size_t anim = w.find("ANIM");
  ASSERT_NE(anim, std::string::npos);
  EXPECT_EQ(w.substr(anim + 12, 2), std::string("\x00\x00", 2)) << "loop count 0";
  EXPECT_EQ(count(w, "ANMF"), 30u);
}

// The video's frames are the PNG path's pictures (within what H.264 at
// crf 18 in yuv420p keeps): frame 10 decoded by ffmpeg is near PNG frame 10
// and farther from frame 20.
TEST(VideoCli, FramesAreThePngPathsPictures) {
  const std::string dir = freshOutputDir("video-same-pixels");
  ASSERT_EQ(runSkinview({"render", "--frames", "0:20", "--size", "320x240", "--out", dir + "/png/{frame}.png"}).exitCode, 0);
  ASSERT_EQ(runSkinview({"render", "--frames", "0:20", "--size", "320x240", "--out", dir + "/arm.mkv"}).exitCode, 0);
  const ProcessResult decode = runProcess({"ffmpeg", "-v", "error", "-i", dir + "/arm.mkv", "-vf", "select=eq(n\\,10)",
                                           "-frames:v", "1", dir + "/decoded10.png"});
  ASSERT_EQ(decode.exitCode, 0) << decode.err;
  auto decoded = skinview::image::readPng(dir + "/decoded10.png");
  auto ten = skinview::image::readPng(dir + "/png/0010.png");
  auto twenty = skinview::image::readPng(dir + "/png/0020.png");
  ASSERT_TRUE(decoded && ten && twenty);
  const double same = skinview::image::compareImages(decoded->image, ten->image).meanAbsoluteDifference;
  const double other = skinview::image::compareImages(decoded->image, twenty->image).meanAbsoluteDifference;
  EXPECT_LT(same, 3.0);
  EXPECT_LT(same * 2, other) << same << " vs " << other;
}

// The colours survive the trip: H.264 and VP9 streams carry BT.709, TV
// range, sRGB transfer and BT.709 primaries in their tags, and ffmpeg,
// decoding by those tags, gives back a saturated background within 2 of the
// PNG's. Decoded as untagged HD is not (BT.601's matrix, what the tags rule
// out), so the check could fail.
TEST(VideoCli, TaggedColoursDecodeToThePngsColours) {
  const std::string dir = freshOutputDir("video-colours");
  const std::vector<std::string> common = {"--size", "320x240", "--background", "#c03020"};
  std::vector<std::string> still = {"render", "--time", "0", "--out", dir + "/still.png"};
  still.insert(still.end(), common.begin(), common.end());
  ASSERT_EQ(runSkinview(still).exitCode, 0);
  auto png = skinview::image::readPng(dir + "/still.png");
  ASSERT_TRUE(png);
  const uint8_t* want = png->image.at(0, 0);  // the background, in a corner
  for (const char* name : {"arm.mp4", "arm.mkv", "arm.webm"}) {
    SCOPED_TRACE(name);
    const std::string video = dir + "/" + name;
    std::vector<std::string> args = {"render", "--frames", "0:3", "--out", video};
    args.insert(args.end(), common.begin(), common.end());
    const ProcessResult made = runSkinview(args);
    ASSERT_EQ(made.exitCode, 0) << made.err;
    const ProcessResult tags = runProcess({"ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                                           "stream=pix_fmt,color_range,color_space,color_transfer,color_primaries",
                                           "-of", "json", video});
    ASSERT_EQ(tags.exitCode, 0) << tags.err;
    const nlohmann::json stream = nlohmann::json::parse(tags.out).at("streams").at(0);
    EXPECT_EQ(stream.value("pix_fmt", ""), "yuv420p");
    EXPECT_EQ(stream.value("color_range", ""), "tv");
    EXPECT_EQ(stream.value("color_space", ""), "bt709");
    EXPECT_EQ(stream.value("color_transfer", ""), "iec61966-2-1");
    EXPECT_EQ(stream.value("color_primaries", ""), "bt709");
    // Frame 0's corner as ffmpeg decodes it: by the tags, then with BT.601.
    int worst[2] = {0, 0};
    for (int matrix = 0; matrix < 2; ++matrix) {
      const std::string filter = matrix == 0 ? "select=eq(n\\,0)" : "select=eq(n\\,0),scale=in_color_matrix=bt601";
      const std::string decoded = dir + "/decoded" + std::to_string(matrix) + ".png";
      const ProcessResult d = runProcess({"ffmpeg", "-v", "error", "-y", "-i", video, "-vf", filter, "-frames:v", "1", decoded});
      ASSERT_EQ(d.exitCode, 0) << d.err;
      auto got = skinview::image::readPng(decoded);
      ASSERT_TRUE(got);
      for (int c = 0; c < 3; ++c) worst[matrix] = std::max(worst[matrix], std::abs(got->image.at(0, 0)[c] - want[c]));
    }
    EXPECT_LE(worst[0], 2) << "by the tags";
    EXPECT_GE(worst[1], 8) << "with BT.601's matrix";
  }
}

TEST(VideoCli, BadRequestsAreRefusedBeforeAnyFile) {
  const std::string dir = freshOutputDir("video-bad");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--out", dir + "/x.avi"}, "--out " + dir + "/x.avi: skinview writes .png pictures, or a video or animated image: .mp4, .mkv, .webm, .gif, .webp"},
      {{"--duration", "1", "--size", "321x240", "--out", dir + "/x.mp4"}, "--size 321x240: H.264 in MP4 needs an even width and height (yuv420p); use 322x240"},
      {{"--duration", "1", "--out", dir + "/x{frame}.webm"}, "a video is one file of every frame; drop {frame}"},
      {{"--duration", "1", "--shard", "1/2", "--out", dir + "/x.mp4"}, "each --shard writes frames"},
      {{"--contact-sheet", "2x2", "--out", dir + "/x.gif"}, "a contact sheet is a PNG picture"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"render"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const ProcessResult r = runSkinview(args);
    EXPECT_EQ(r.exitCode, 2) << c.message << "\n" << r.err;
    EXPECT_CONTAINS(r.err, c.message);
  }
  EXPECT_TRUE(filesIn(dir).empty());
}

// Without ffmpeg, with an ffmpeg that lacks the encoder, and with one that
// dies in the middle: exit 1, the reason, and no file (no temporary either).
TEST(VideoCli, AMissingOrFailingFfmpegIsNamedAndLeavesNothing) {
  const std::string dir = freshOutputDir("video-ffmpeg");
  std::filesystem::create_directories(dir + "/out");
  // A PATH with only `timeout` (which runProcess runs skinview under) on it.
  const std::string bare = dir + "/bare-path";
  std::filesystem::create_directories(bare);
  std::filesystem::create_symlink("/usr/bin/timeout", bare + "/timeout");
  const ProcessResult none = runProcess({skinviewPath(), "render", "--duration", "1", "--out", dir + "/out/x.mp4"},
                                        {{"PATH", bare}});
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_CONTAINS(none.err, "needs the ffmpeg program, which is not on the PATH (Debian: apt install ffmpeg)");
  // A stand-in ffmpeg: without libx264 (it stops at once as ffmpeg does, with
  // its message), or dying after reading a little of the stream.
  const std::string fakes = dir + "/fake";
  std::filesystem::create_directories(fakes);
  std::ofstream(fakes + "/ffmpeg") << "#!/bin/sh\n"
                                      "case \"$*\" in *libx264*) echo \"Unknown encoder 'libx264'\" >&2; exit 1;; esac\n"
                                      "head -c 1000 >/dev/null; echo 'Conversion failed!' >&2; exit 1\n";
  std::filesystem::permissions(fakes + "/ffmpeg", std::filesystem::perms::owner_all);
  const ProcessResult noEncoder = runProcess({skinviewPath(), "render", "--duration", "1", "--out", dir + "/out/x.mp4"},
                                             {{"PATH", fakes + ":/usr/bin:/bin"}});
  EXPECT_EQ(noEncoder.exitCode, 1);
  EXPECT_CONTAINS(noEncoder.err, "cannot write '" + dir + "/out/x.mp4': the system's ffmpeg (" + fakes +
                                     "/ffmpeg) has no libx264 encoder, which .mp4 needs");
  EXPECT_CONTAINS(noEncoder.err, "Unknown encoder 'libx264'");
  EXPECT_TRUE(filesIn(dir + "/out").empty()) << "nothing half-written";
  const ProcessResult dies = runProcess({skinviewPath(), "render", "--duration", "1", "--out", dir + "/out/x.gif"},
                                        {{"PATH", fakes + ":/usr/bin:/bin"}});
  EXPECT_EQ(dies.exitCode, 1);
  EXPECT_CONTAINS(dies.err, "cannot write '" + dir + "/out/x.gif'");
  EXPECT_CONTAINS(dies.err, "Conversion failed!");
  EXPECT_TRUE(filesIn(dir + "/out").empty()) << "nothing half-written";
}

// The encoder starts with the command, while the model loads, when the
// target's folder is there; a folder still to be made gets it after the
// checks, as before. Both write the video, and --timings shows the start.
// A command that fails after the early start (a model that does not load)
// leaves neither the video nor its temporary.
TEST(VideoCli, TheEncoderStartsEarlyOrAfterTheFolderIsMadeAndAFailureLeavesNothing) {
  const std::string dir = freshOutputDir("video-early");
  // When the encoder's start began, against the offscreen target's (made
  // once Vulkan is up, after the output folders), from --timings --json.
  const auto starts = [](const ProcessResult& r) {
    std::pair<double, double> encoderAndTarget{-1.0, -1.0};
    const nlohmann::json report = nlohmann::json::parse(r.out);
    for (const nlohmann::json& stage : report.at("timings").at("stages")) {
      const std::string name = stage.at("name").get<std::string>();
      if (name == "video encoder start (ffmpeg)") encoderAndTarget.first = stage.at("startMs").get<double>();
      if (name == "offscreen target") encoderAndTarget.second = stage.at("startMs").get<double>();
    }
    return encoderAndTarget;
  };
  const ProcessResult early = runSkinview({"render", "--duration", "1", "--size", "160x120", "--timings", "--json",
                                           "--out", dir + "/arm.mp4"});
  ASSERT_EQ(early.exitCode, 0) << early.err;
  EXPECT_EQ(probe(dir + "/arm.mp4").frames, 30);
  const auto [earlyEncoder, earlyTarget] = starts(early);
  EXPECT_GE(earlyEncoder, 0.0);
  EXPECT_LT(earlyEncoder, earlyTarget) << "started with the command";
  const ProcessResult later = runSkinview({"render", "--duration", "1", "--size", "160x120", "--timings", "--json",
                                           "--out", dir + "/new/folder/arm.mp4"});
  ASSERT_EQ(later.exitCode, 0) << later.err;
  EXPECT_EQ(probe(dir + "/new/folder/arm.mp4").frames, 30);
  const auto [laterEncoder, laterTarget] = starts(later);
  EXPECT_GT(laterEncoder, laterTarget) << "started once the folder was made";

  std::filesystem::create_directories(dir + "/failed");
  const std::string broken = dir + "/broken.gltf";
  std::ofstream(broken) << "{ \"asset\": ";
  const ProcessResult failed = runSkinview({"render", broken, "--duration", "1", "--out", dir + "/failed/x.mp4"});
  EXPECT_EQ(failed.exitCode, 1) << failed.err;
  EXPECT_CONTAINS(failed.err, broken);
  EXPECT_TRUE(filesIn(dir + "/failed").empty()) << "no video, no temporary";
}

// Four Slurm-style shards (their environment alone) write a 120-frame
// sequence as PNGs; the documented ffmpeg line joins them into one video of
// exactly 120 frames.
TEST(VideoCli, FourShardsJoinIntoOneVideo) {
  const std::string dir = freshOutputDir("video-shards");
  for (int task = 0; task < 4; ++task) {
    const ProcessResult r = runProcess(
        {skinviewPath(), "render", "--duration", "4", "--size", "96x72", "--shard", "auto", "--out", dir + "/frames/{frame}.png"},
        {{"SLURM_ARRAY_TASK_ID", std::to_string(task)}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "3"},
         {"SLURM_ARRAY_TASK_COUNT", ""}, {"SLURM_ARRAY_TASK_STEP", ""}, {"JOB_COMPLETION_INDEX", ""}, {"PARALLEL_SEQ", ""}});
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  EXPECT_EQ(filesIn(dir + "/frames").size(), 120u);
  const ProcessResult join = runProcess({"ffmpeg", "-v", "error", "-framerate", "30", "-i", dir + "/frames/%04d.png",
                                         "-c:v", "libx264", "-pix_fmt", "yuv420p", dir + "/walk.mp4"});
  ASSERT_EQ(join.exitCode, 0) << join.err;
  const Probe p = probe(dir + "/walk.mp4");
  EXPECT_EQ(p.frames, 120);
  EXPECT_EQ(p.rate, "30/1");
}

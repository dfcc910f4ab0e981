#include "analyzers/replay/clip_export.h"

#include <cstdio>

namespace skillscope::replay {

std::vector<std::string> clip_paths(const std::string& out, std::size_t clips) {
  if (clips == 1) return {out};
  const std::size_t slash = out.find_last_of('/');
  const std::size_t name = slash == std::string::npos ? 0 : slash + 1;
  const std::size_t dot = out.find('.', name + 1);  // a leading dot is part of the name
  const std::string stem = dot == std::string::npos ? out : out.substr(0, dot);
  const std::string ext = dot == std::string::npos ? "" : out.substr(dot);
  std::vector<std::string> paths;
  for (std::size_t i = 0; i < clips; ++i) {
    char n[32];
    std::snprintf(n, sizeof n, "_%02zu", i + 1);
    paths.push_back(stem + n + ext);
  }
  return paths;
}

Result<std::vector<log::CutReport>> export_clips(const std::string& log,
                                                 const std::vector<Clip>& clips,
                                                 const std::string& out) {
  if (clips.empty())
    return Error::of(ErrorCode::kInvalidArgument, out, std::nullopt, "no clip to export");
  const auto paths = clip_paths(out, clips.size());
  std::vector<log::CutReport> reports;
  for (std::size_t i = 0; i < clips.size(); ++i) {
    log::CutOptions o;
    o.from_s = clips[i].t0;
    o.to_s = clips[i].t1;
    auto r = log::cut_log(log, paths[i], o);
    if (!r) {
      Error e = r.error();
      e.message = "clip " + std::to_string(i + 1) + " (" + std::to_string(clips[i].t0) + " to " +
                  std::to_string(clips[i].t1) + " s): " + e.message;
      return e;
    }
    reports.push_back(*r);
  }
  return reports;
}

}  // namespace skillscope::replay

#include "analyzers/store/content_hash.h"

#include <xxhash.h>

#include <cstdio>
#include <memory>
#include <vector>

namespace skillscope::analyzers::store {

Result<std::string> content_hash(const std::string& path) { return content_hash(path, nullptr); }

Result<std::string> content_hash(const std::string& path,
                                 const std::function<bool(std::uint64_t bytes)>& go_on) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) return Error{path, std::nullopt, "cannot open to hash"};
  std::unique_ptr<XXH3_state_t, XXH_errorcode (*)(XXH3_state_t*)> st(XXH3_createState(),
                                                                     &XXH3_freeState);
  XXH3_64bits_reset(st.get());
  std::vector<char> buf(1 << 20);
  std::size_t n;
  std::uint64_t done = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), f.get())) > 0) {
    XXH3_64bits_update(st.get(), buf.data(), n);
    done += n;
    if (go_on && !go_on(done)) return Error{path, done, "hashing stopped before the end"};
  }
  if (std::ferror(f.get())) return Error{path, std::nullopt, "read failed while hashing"};
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(XXH3_64bits_digest(st.get())));
  return std::string(hex);
}

}  // namespace skillscope::analyzers::store

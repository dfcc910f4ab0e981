#include <cstdio>
#include <cstdlib>
#include "core/world/world_stream.h"
using namespace skillscope;
int main(int argc, char** argv) {
  double from = atof(argv[2]), to = atof(argv[3]);
  auto s = world::WorldStream::open(argv[1], {});
  std::optional<Timestamp> t0;
  while (auto f = s->next()) {
    if (!t0) t0 = *s->first_record_time();
    double t = (f->time - *t0).to_seconds();
    if (t < from || t > to || !f->ball) continue;
    std::printf("%.3f ball %.3f %.3f v %.2f %.2f |", t, f->ball->pos.x(), f->ball->pos.y(), f->ball->vel.x(), f->ball->vel.y());
    for (auto& r : f->robots) { double d = (r.pos - f->ball->pos).norm(); if (d < 0.6) std::printf(" %c%u d%.3f h%.2f", r.team==world::TeamColor::kBlue?'b':'y', r.id, d, r.heading); }
    std::printf("\n");
  }
}

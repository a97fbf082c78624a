// response models (hipan-response/1, models/lowlevel/response.yaml): yaml text -> ResponseModel.
// what parses must answer every query the body tier makes, with finite numbers where its inputs are.
#include <cmath>

#include "fuzz_input.h"
#include "hipan/body/response.h"

using namespace hipan;

HIPAN_FUZZ_TARGET(response) {
  ResponseModel m;
  if (!fuzz::accepts([&] { m = ResponseModel::from_config(ConfigReader::parse(fuzz::text(data, size), "fuzz.yaml")); })) {
    return 0;
  }
  for (const ChannelResponse& ch : m.channels) {
    for (const double c : {-2.0, 0.0, 0.3, 1.0, 5.0}) {
      const ResponsePoint p = ch.at(c);
      if (!std::isfinite(p.gain) || !std::isfinite(p.tau)) fuzz::finding("a response point is not finite");
    }
  }
  (void)m.max_delay();
  if (!m.posture.empty()) {
    for (const double h : {0.0, 0.2, 0.5}) {
      for (const double roll : {-1.0, 0.0, 0.7}) {
        (void)m.posture.deviation(h, roll);
        (void)m.posture.falls_per_s(h, roll);
      }
    }
    fuzz::accepts([&] { (void)reach_shape(m.posture); });
  }
  return 0;
}

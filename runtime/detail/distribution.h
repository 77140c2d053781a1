// A duration: a constant or one of the stochastic delays of seed 000 (Definition 3). The search
// plans on a point value (the mean unless the rule says otherwise); the simulator samples.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace fas {

enum class DistributionKind : unsigned char { Constant, Uniform, Gauss, Triangular, Exponential };

struct Distribution {
  DistributionKind kind = DistributionKind::Constant;
  double a = 0, b = 0, c = 0;  // constant: a; uniform(a,b); gauss(a=mean,b=sd);
                               // triangular(a=min,b=mode,c=max); exponential(a=mean)

  static Distribution constant(double v) { return {DistributionKind::Constant, v, 0, 0}; }

  [[nodiscard]] double mean() const;
  // Why these parameters make no duration (e.g. "uniform(3, 2) has its low end above its
  // high end"), or nothing when they are valid. One check serves .fas delays and .aog times.
  [[nodiscard]] std::optional<std::string> invalid_reason() const;
  [[nodiscard]] std::string to_string() const;
};

// The distribution a function name calls, with its number of parameters; nothing if unknown.
struct DistributionSignature {
  DistributionKind kind;
  int arity;
};
std::optional<DistributionSignature> find_distribution(std::string_view name);
std::string_view distribution_name(DistributionKind kind);

}  // namespace fas

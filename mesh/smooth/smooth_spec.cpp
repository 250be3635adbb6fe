#include "mesh/smooth/smooth_spec.h"

#include "mesh/core/enum_names.h"

namespace tetopt {

const char* ToString(SmoothMethod method) {
  switch (method) {
    case SmoothMethod::kLaplacian: return "lap";
    case SmoothMethod::kSmartLaplacian: return "smartlap";
    case SmoothMethod::kOptimize: return "opt";
    case SmoothMethod::kCeres: return "ceres";
    case SmoothMethod::kGlobal: return "global";
  }
  return "unknown";
}

bool FromString(std::string_view name, SmoothMethod* method) {
  return FromStringAmong(name,
                         {SmoothMethod::kLaplacian, SmoothMethod::kSmartLaplacian, SmoothMethod::kOptimize,
                          SmoothMethod::kCeres, SmoothMethod::kGlobal},
                         method);
}

namespace {

template <typename C>
std::string SpecToString(const BasicSmoothSpec<C>& spec) {
  if (spec.method == SmoothMethod::kLaplacian) return ToString(spec.method);
  return std::string(ToString(spec.method)) + ":" + quality::ToString(spec.criterion);
}

template <typename C>
bool SpecFromString(std::string_view text, BasicSmoothSpec<C>* spec) {
  const std::size_t colon = text.find(':');
  BasicSmoothSpec<C> parsed;
  if (!FromString(text.substr(0, colon), &parsed.method)) return false;
  if (parsed.method == SmoothMethod::kLaplacian) {
    if (colon != std::string_view::npos) return false;
    parsed.criterion = SmoothCriterionDefaults<C>::kLaplacian;
  } else if (colon == std::string_view::npos ||
             !quality::FromString(text.substr(colon + 1), &parsed.criterion)) {
    return false;
  }
  *spec = parsed;
  return true;
}

}  // namespace

std::string ToString(const SmoothSpec& spec) { return SpecToString(spec); }
bool FromString(std::string_view text, SmoothSpec* spec) { return SpecFromString(text, spec); }
std::string ToString(const HexSmoothSpec& spec) { return SpecToString(spec); }
bool FromString(std::string_view text, HexSmoothSpec* spec) { return SpecFromString(text, spec); }

const char* ToString(SmoothOrder order) {
  switch (order) {
    case SmoothOrder::kMeshOrder: return "mesh";
    case SmoothOrder::kWorstFirst: return "worst-first";
  }
  return "unknown";
}

bool FromString(std::string_view name, SmoothOrder* order) {
  return FromStringAmong(name, {SmoothOrder::kMeshOrder, SmoothOrder::kWorstFirst}, order);
}

const char* ToString(OptStart start) {
  switch (start) {
    case OptStart::kCurrent: return "current";
    case OptStart::kLaplacian: return "laplacian";
  }
  return "unknown";
}

bool FromString(std::string_view name, OptStart* start) {
  return FromStringAmong(name, {OptStart::kCurrent, OptStart::kLaplacian}, start);
}

}  // namespace tetopt

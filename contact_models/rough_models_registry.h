// What the rough-model registration knows, for messages and `liggghts-rough -h`.
#ifndef LIGGGHTS_ROUGH_REGISTRY_H
#define LIGGGHTS_ROUGH_REGISTRY_H
#include <string>
namespace liggghts_rough {
std::string supported_combinations_text(const std::string &separator);
std::string model_names_text();
}  // namespace liggghts_rough
#endif

#include <app/command.h>

#include <utility>

namespace posable::app {
namespace {

template <std::size_t I = 0>
bool find(std::string_view name, Command& out) {
  if constexpr (I < std::variant_size_v<Command>) {
    using Alternative = std::variant_alternative_t<I, Command>;
    if (name == Alternative::name) {
      out = Alternative{};
      return true;
    }
    return find<I + 1>(name, out);
  } else {
    return false;
  }
}

}  // namespace

const char* name_of(const Command& command) {
  return std::visit([](const auto& c) { return std::decay_t<decltype(c)>::name; }, command);
}

bool command_named(std::string_view name, Command& command) { return find(name, command); }

}  // namespace posable::app

// Builds a std::visit visitor from lambdas.
#pragma once

namespace skillscope {
template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;
}  // namespace skillscope

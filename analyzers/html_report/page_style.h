// The report pages' style sheet: light by default, dark under prefers-color-scheme, and a
// print style (white paper, no shadows, figures kept whole).
#pragma once

namespace skillscope::analyzers::html {

extern const char* const kPageStyle;

}  // namespace skillscope::analyzers::html

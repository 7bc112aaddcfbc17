#pragma once
// The browser files of the report pages, compiled in from src/reports/web/ and third_party/uplot/
// (src/reports/web/embed.cmake), so that a page carries all it needs: it opens from file:// and
// from a copied folder, with no server and no network.

#include <string_view>

namespace mexi::web {

std::string_view UplotJs();  // uPlot 1.6.32, MIT (third_party/uplot/)
std::string_view UplotCss();
std::string_view ReportJs();  // the trace explorer, the video's time, the batch's overlay
std::string_view ReportCss();

}  // namespace mexi::web

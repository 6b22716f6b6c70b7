#pragma once
// SIGINT and SIGTERM end the process as they would by default, after removing the files registered
// with core/interrupt_cleanup.hpp (a video's partial file), so an interrupted command leaves no
// litter.  pdw's main() installs it first thing.

namespace pdw::io {

void remove_registered_files_on_interrupt();

}  // namespace pdw::io

// aras-shm-clean: removes the Fast DDS shared-memory files of dead processes (a node killed or
// crashed leaves about 0.5 MB in RAM-backed /dev/shm each time) and says how much. Each systemd
// unit runs it before its node starts (ExecStartPre=); files of live participants, and any
// younger than --min-age, stay.
//   aras-shm-clean [--dir DIR] [--min-age S]
#include <cstdio>
#include <string>

#include "aras/runtime/cli.hpp"
#include "aras/runtime/shared_memory.hpp"

int main(int argc, char** argv) {
  std::string dir = "/dev/shm";
  double min_age = 1.0;  // [s]
  const auto app =
      aras::runtime::make_cli("aras-shm-clean",
                              "usage: aras-shm-clean [--dir DIR] [--min-age S]\n"
                              "Removes the Fast DDS shared-memory files of dead processes.");
  app->add_option("--dir", dir, "where Fast DDS keeps them (default /dev/shm)")->type_name("DIR");
  app->add_option("--min-age", min_age, "leave files younger than this, their owner starting [s]")
      ->check(aras::runtime::number_in(0.0, 3600.0));
  return aras::runtime::run_cli(*app, argc, argv, [&] {
    const aras::runtime::StaleSharedMemory removed =
        aras::runtime::remove_stale_shared_memory(dir, min_age);
    std::printf("aras-shm-clean: removed %llu files of dead processes (%llu KiB) from %s\n",
                static_cast<unsigned long long>(removed.files),
                static_cast<unsigned long long>(removed.bytes / 1024), dir.c_str());
    return 0;
  });
}

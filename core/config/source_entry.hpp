#pragma once
// A row of a registry generated from the files of a folder (cmake/EntryList.cmake): the file's
// stem, the name of the folder it sits in, and the function named after the file that makes its
// entry (nullptr when this build leaves the file out, so the registry can still say why).

namespace pedilab {

template <class Entry>
struct SourceEntry {
  const char* stem;
  const char* folder;
  Entry (*make)();
};

}  // namespace pedilab

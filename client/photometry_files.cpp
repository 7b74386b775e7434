#include "client/photometry_files.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "luxbound/photometry/photometry.h"

namespace luxbound::client {

absl::Status inline_photometry_files(const std::string& scene_path, v1::Scene* scene) {
  const std::filesystem::path base = std::filesystem::path(scene_path).parent_path();
  for (int i = 0; i < scene->luminaires_size(); ++i) {
    v1::Luminaire* l = scene->mutable_luminaires(i);
    const bool ies = l->photometry_case() == v1::Luminaire::kIesFile;
    if (!ies && l->photometry_case() != v1::Luminaire::kLdtFile) continue;
    const std::string name = ies ? l->ies_file() : l->ldt_file();
    const std::string field = absl::StrCat("luminaires[", i, "].", ies ? "ies_file" : "ldt_file");
    const std::filesystem::path path =
        std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : base / name;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      return absl::InvalidArgumentError(absl::StrCat(field, ": cannot read \"", name, "\" (",
                                                     path.string(), "): ", std::strerror(errno)));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().size() > photometry::kMaxFileBytes) {
      return absl::InvalidArgumentError(absl::StrCat(field, ": \"", name, "\" has more than ",
                                                     photometry::kMaxFileBytes, " bytes"));
    }
    if (ies) {
      l->set_ies(text.str());
    } else {
      l->set_ldt(text.str());
    }
  }
  return absl::OkStatus();
}

}  // namespace luxbound::client

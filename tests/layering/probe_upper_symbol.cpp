// Linked with aloft_world alone, this program calls config's config_keys() through a declaration
// of its own (no header of config can be included here): it must not link, since aloft_world
// does not link aloft_config (lib/layers.txt).
#include <vector>

namespace aloft {
struct ConfigKeyInfo;
std::vector<ConfigKeyInfo> config_keys();
}  // namespace aloft

int main() {
  auto* volatile keys = &aloft::config_keys;
  return keys == nullptr ? 1 : 0;
}

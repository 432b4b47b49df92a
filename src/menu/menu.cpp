#include "menu/menu.hpp"

#include <istream>
#include <ostream>

namespace tmbs::menu {

int run_menu(std::istream& /*in*/, std::ostream& out, std::ostream& /*err*/,
             const MenuOptions& /*options*/) {
  out << "tmbs: the menu is not ported yet\n";
  return 0;
}

}  // namespace tmbs::menu

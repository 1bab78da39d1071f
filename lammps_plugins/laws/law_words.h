// The words of a law in pair_coeff dp3d: each law reads the numbers after its keyword
// (parse_NAME in its header) and checks them; what is wrong is thrown as a LawWordsError,
// which pair_coeff reports as a LAMMPS error.
#ifndef DP3D_LAW_WORDS_H
#define DP3D_LAW_WORDS_H

#include <cstdio>
#include <stdexcept>
#include <string>

namespace dp3d {

struct LawWordsError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// value must be >= 0 (strictly > 0 when positive), else 'NAME must be >= 0, found V'
inline double checked(double value, const char *name, bool positive = false)
{
  if (positive ? !(value > 0.0) : !(value >= 0.0)) {
    char found[32];
    snprintf(found, sizeof(found), "%g", value);
    throw LawWordsError(std::string(name) + (positive ? " must be > 0" : " must be >= 0") +
                        ", found " + found);
  }
  return value;
}

}    // namespace dp3d

#endif

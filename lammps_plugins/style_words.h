// The words of a style's keywords that choose one of two settings ('slip whole|elastic').
#ifndef DP3D_STYLE_WORDS_H
#define DP3D_STYLE_WORDS_H

#include "error.h"

#include <cstring>

namespace dp3d {

// true for the word 'yes', false for 'no'; any other word is an error naming the style's
// keyword and both words
inline bool one_of_two(LAMMPS_NS::Error *error, const char *style, const char *keyword,
                       const char *word, const char *yes, const char *no)
{
  if (strcmp(word, yes) == 0) return true;
  if (strcmp(word, no) != 0)
    error->all(FLERR, "{}: {} must be {} or {}, found '{}'", style, keyword, yes, no, word);
  return false;
}

}    // namespace dp3d

#endif

// Our own declaration of the LAMMPS plugin registration record.
// The wheel does not ship lammpsplugin.h; the member order below is the
// one checked against the pinned 22 Jul 2025 build
// (docs/references.md section 4).
#ifndef DP3D_LAMMPSPLUGIN_ABI_H
#define DP3D_LAMMPSPLUGIN_ABI_H

extern "C" {
typedef void *(lammpsplugin_factory1)(void *);
typedef void *(lammpsplugin_factory2)(void *, int, char **);

typedef struct {
  const char *version;
  const char *style;
  const char *name;
  const char *info;
  const char *author;
  union {
    lammpsplugin_factory1 *v1;    // pair, bond, angle, dihedral, improper
    lammpsplugin_factory2 *v2;    // fix, compute, region
  } creator;
  void *handle;
} lammpsplugin_t;

typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);
}

#endif

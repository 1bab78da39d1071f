// The state a contact keeps from one step to the next (its history), declared by the laws
// that use it. The pair assembles the layout from the laws of its scene; the layout sets
// the size of LAMMPS's NEIGH_HISTORY, how a contact's values change when LAMMPS swaps i and
// j, the contact list, and the history files (the _histc columns h_x h_y h_z delta_max
// flag N_1, docs/outputs.md), all by name.
#ifndef DP3D_LAW_CONTACT_STATE_H
#define DP3D_LAW_CONTACT_STATE_H

namespace dp3d {

enum HistoryValue {
  TANGENTIAL_SLIP = 0,    // delta_t of eq. (4), 3 values on particle i (Mindlin, shear, Coulomb)
  LARGEST_OVERLAP,        // delta_max (plastic, eq. 10; coated, Fig. 30) or delta_1 (eq. 14)
  CONTACT_FLAG,           // 1 plastic / on branch 2 / bonded, 2 snapped off or bond broken
  BOND_FORCE,             // N_1 of eqs. (14)-(19), large_dens
  BOND_REFERENCE,         // delta_0 of eq. (35): the overlap when the bond was made
  BOND_TWIST,             // theta_N of eq. (36): the relative rotation about n
  BOND_BENDING,           // theta_T of eq. (37), 3 values on particle i
  SINTER_NECK,            // a^2 - 4 R* delta of a sintering neck (laws/sintering.h)
  NHISTORY_VALUES
};

inline int history_value_size(HistoryValue v)
{
  return v == TANGENTIAL_SLIP || v == BOND_BENDING ? 3 : 1;
}

// the most a contact can keep: every value declared
constexpr int HISTORY_CAPACITY = 3 + 1 + 1 + 1 + 1 + 1 + 3 + 1;

// a vector on particle i, and the rotation of i relative to j, change sign when the
// contact is seen from j; the rest is the same from both particles
inline bool negated_on_swap(HistoryValue v)
{
  return v == TANGENTIAL_SLIP || v == BOND_TWIST || v == BOND_BENDING;
}

// the first column of each value in a history file row after the tags (h_x h_y h_z
// delta_max flag N_1 delta_0 theta_N theta_Tx theta_Ty theta_Tz neck): the file's layout,
// whatever the scene keeps
inline int history_file_column(HistoryValue v)
{
  static const int column[NHISTORY_VALUES] = {0, 3, 4, 5, 6, 7, 8, 11};
  return column[v];
}

class HistoryLayout {
 public:
  HistoryLayout() { clear(); }
  void clear()
  {
    for (int &o : offset_) o = -1;
    size_ = 0;
  }
  // a law declares a value it keeps; declared twice, it is kept once
  void declare(HistoryValue v)
  {
    if (offset_[v] >= 0) return;
    offset_[v] = size_;
    size_ += history_value_size(v);
  }
  bool has(HistoryValue v) const { return offset_[v] >= 0; }
  int offset(HistoryValue v) const { return offset_[v]; }
  int size() const { return size_; }
  bool copies_on_swap() const
  {
    for (int v = 0; v < NHISTORY_VALUES; v++)
      if (has((HistoryValue) v) && !negated_on_swap((HistoryValue) v)) return true;
    return false;
  }
  // the k-th number of value v in a contact's history hist, 0 when the scene keeps none
  double get(const double *hist, HistoryValue v, int k = 0) const
  {
    return has(v) && hist ? hist[offset_[v] + k] : 0.0;
  }
  // the same contact's history seen from the other particle
  void transfer(const double *source, double *target) const
  {
    for (int v = 0; v < NHISTORY_VALUES; v++) {
      const HistoryValue hv = (HistoryValue) v;
      if (!has(hv)) continue;
      for (int k = 0; k < history_value_size(hv); k++) {
        const double x = source[offset_[v] + k];
        target[offset_[v] + k] = negated_on_swap(hv) ? -x : x;
      }
    }
  }
  // a history file row's values (after the tags; file_values of them) into hist; swap: the
  // row was written from the other particle
  void from_file_row(const double *row, int file_values, bool swap, double *hist) const
  {
    for (int v = 0; v < NHISTORY_VALUES; v++) {
      const HistoryValue hv = (HistoryValue) v;
      if (!has(hv)) continue;
      for (int k = 0; k < history_value_size(hv); k++) {
        const int col = history_file_column(hv) + k;
        const double x = col < file_values ? row[col] : 0.0;
        hist[offset_[v] + k] = swap && negated_on_swap(hv) ? -x : x;
      }
    }
  }

 private:
  int offset_[NHISTORY_VALUES];
  int size_;
};

}    // namespace dp3d

#endif

#pragma once
// One study case of the literature survey in the seed's Table 4 (Peng et al. 2014).
#include <string>
#include <string_view>

namespace cfddem::literature {

enum class Dimension { two_d, pseudo_two_d, three_d };
enum class FluidSystem { gas_solid, liquid_solid };
enum class VoidFractionMethod { pcm, analytical, not_specified };

std::string_view to_string(Dimension d);      // "2D", "Pseudo2D", "3D" as in the data file
std::string_view to_string(FluidSystem s);    // "G-S", "L-S"
std::string_view to_string(VoidFractionMethod m);  // "PCM", "Analytical", "NS"

struct StudyCase {
  int line;                // line in the data file, for messages
  int number;              // case number 1..47 in table order
  std::string author;
  int reference;           // reference number in the seed
  Dimension dimension;
  FluidSystem system;
  double particle_diameter;  // m (the larger one for binary mixtures, as the seed did)
  double domain_to_particle; // S_d/d_p as printed
  double domain_to_cell;     // S_d/S_c
  double cell_to_particle;   // S_c/d_p
  VoidFractionMethod method;
  std::string note;          // provenance: what was corrected from the extracted seed

  // (S_d/S_c)(S_c/d_p) / (S_d/d_p) - 1: how far the printed row is from the identity.
  double identity_deviation() const { return domain_to_cell * cell_to_particle / domain_to_particle - 1.0; }
};

}  // namespace cfddem::literature

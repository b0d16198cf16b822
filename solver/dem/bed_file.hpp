#pragma once
// Particle beds on disk, so a settled bed can start later scenes. CSV (RFC 4180), SI units:
//   lines starting with '#' are comments (the writer records the box and how the bed was made);
//   header  id,x,y,z,radius,density   then one row per particle, in id order.
// Optional columns vx,vy,vz are read when present (the writer leaves them out: a settled bed is at rest).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "solver/dem/particles.hpp"

namespace cfddem::dem {

// The CSV text of a bed (rows sorted by id); `comments` become '#' lines at the top.
std::string bed_csv(const Particles& particles, const std::vector<std::string>& comments);

// Writes whole or not at all (core::write_file_atomically).
void write_bed_csv(const std::filesystem::path& path, const Particles& particles, const std::vector<std::string>& comments);

// A bed file is a regular file of at most kMaxBedFileBytes holding at most kMaxBedParticles rows
// (the scene's largest pour), so a device (/dev/zero), a folder or a runaway file is refused at once.
inline constexpr std::uintmax_t kMaxBedFileBytes = std::uintmax_t{2} << 30;
inline constexpr std::size_t kMaxBedParticles = 10'000'000;

// Reads a bed; core::InputError naming file:line on a missing column or a bad number. A UTF-8
// byte-order mark before the header is skipped.
Particles read_bed_csv(const std::filesystem::path& path);

}  // namespace cfddem::dem

// Classes 5, 1, 0, 3, 4: SYNC, motor frames, torque commands, F/T and skin samples.
#pragma once

#include <array>
#include <cstdint>
#include <tuple>

#include "skinwbc/proto/message_constants.hpp"
#include "skinwbc/proto/schema.hpp"

namespace skinwbc::proto {

// ---------------------------------------------------------------------------------------------------
// Class 5: sync / time
struct Sync {
  std::uint32_t cycle = 0;
  static constexpr MessageInfo info{"Sync",
                                    MsgClass::sync,
                                    0x0,
                                    0,
                                    0,
                                    0,
                                    4,
                                    false,
                                    Direction::to_board,
                                    "every control period (1 kHz) in lock-step mode",
                                    "CANopen-style SYNC. Boards sample and send on it; the cycle counter pairs replies."};
  static constexpr auto schema() { return std::tuple{field(&Sync::cycle, "cycle", 0, 32, 0, UINT32_MAX, "cycle counter, wraps")}; }
};

// ---------------------------------------------------------------------------------------------------
// Class 1: motor boards -> host. One frame per quantity, 3 joints each; `cycle` is the low byte of
// the SYNC cycle it answers, so the host pairs the three frames and counts losses.
struct JointFrame {
  std::uint8_t cycle = 0;
  std::array<std::int16_t, kJointsPerFrame> value{};
  std::uint8_t valid_mask = 0;  // bit j: joint j present
  bool fault = false;
};
// What differs between the periodic frames that share one layout.
struct FrameSpec {
  std::uint8_t type;  // ID[3:0]
  const char* name;
  const char* doc;
  const char* value_doc;
  double lsb;
  const char* unit;
};

template <const FrameSpec& S>
struct JointFrameT : JointFrame {
  static constexpr MessageInfo info{S.name, MsgClass::motor_periodic, S.type, 0, 0, 0, 8, false, Direction::to_host, "after each SYNC (1 kHz)",
                                    S.doc};
  static constexpr auto schema() {
    return std::tuple{field(&JointFrame::cycle, "cycle", 0, 8, 0, 255, "low byte of the SYNC cycle"),
                      field(&JointFrame::value, "value", 8, 16, INT16_MIN, INT16_MAX, S.value_doc, S.lsb, S.unit),
                      field(&JointFrame::valid_mask, "valid_mask", 56, 3, 0, 7, "bit j: joint j present"),
                      field(&JointFrame::fault, "fault", 59, 1, 0, 1, "board fault (torque zeroed)")};
  }
};
inline constexpr FrameSpec kJointPositionSpec{0x0, "JointPosition", "Joint positions, ±3.2767 rad.", "per joint", 1e-4, "rad"};
inline constexpr FrameSpec kJointVelocitySpec{0x1, "JointVelocity", "Joint velocities, ±32.767 rad/s.", "per joint", 1e-3, "rad/s"};
inline constexpr FrameSpec kJointTorqueSpec{0x2, "JointTorque", "Measured joint torques, ±327.67 N·m.", "per joint", 1e-2, "N·m"};
using JointPosition = JointFrameT<kJointPositionSpec>;
using JointVelocity = JointFrameT<kJointVelocitySpec>;
using JointTorque = JointFrameT<kJointTorqueSpec>;

// Class 0: host -> motor board.
struct TorqueCommand {
  std::uint8_t seq = 0;
  std::array<std::int16_t, kJointsPerFrame> torque{};
  static constexpr MessageInfo info{"TorqueCommand",
                                    MsgClass::motor_polling,
                                    0,
                                    0x01,
                                    8,
                                    0,
                                    8,
                                    false,
                                    Direction::to_board,
                                    "every control period (1 kHz)",
                                    "Desired joint torques, ±327.67 N·m. Boards zero the torque when commands stop."};
  static constexpr auto schema() {
    return std::tuple{field(&TorqueCommand::seq, "seq", 8, 8, 0, 255, "sequence counter"),
                      field(&TorqueCommand::torque, "torque", 16, 16, INT16_MIN, INT16_MAX, "per joint", 1e-2, "N·m")};
  }
};

// ---------------------------------------------------------------------------------------------------
// Periodic sensor samples (F/T, skin) carry `seq`. Free-running it counts the board's samples; in
// lock step it is the low bits of the SYNC cycle the sample answers (8 bits F/T, 6 bits skin), as
// the motor boards' `cycle`, so the host pairs every sample with its own SYNC (SyncCycle).
inline constexpr const char* kSeqDoc = "lock step: the answered SYNC cycle's low bits; free-running: sample counter";

// Class 3: F/T boards -> host. Force and torque frames share `seq`, so the host pairs them.
struct FtQ15Frame {
  std::array<std::int16_t, 3> value{};
  std::uint8_t seq = 0;
  std::uint8_t saturated = 0;
};
template <const FrameSpec& S>
struct FtQ15FrameT : FtQ15Frame {
  static constexpr MessageInfo info{S.name, MsgClass::ft_periodic, S.type, 0, 0, 0, 8, false, Direction::to_host, "every F/T period (1 kHz default)",
                                    S.doc};
  static constexpr auto schema() {
    return std::tuple{field(&FtQ15Frame::value, "value", 0, 16, INT16_MIN, INT16_MAX, S.value_doc, S.lsb, S.unit),
                      field(&FtQ15Frame::seq, "seq", 48, 8, 0, 255,
                            "shared by the frames of one sample; lock step: the SYNC cycle's low byte, free-running: sample counter"),
                      field(&FtQ15Frame::saturated, "saturated", 56, 3, 0, 7, "bit i: channel i saturated, last good value held")};
  }
};
inline constexpr FrameSpec kFtForceSpec{0xA,         "FtForce", "Calibrated force x, y, z in Q15 of the force full scale.", "Q15 of full scale",
                                        1.0 / 32768, "FS"};
inline constexpr FrameSpec kFtTorqueSpec{0xB,         "FtTorque", "Calibrated torque x, y, z in Q15 of the torque full scale.", "Q15 of full scale",
                                         1.0 / 32768, "FS"};
inline constexpr FrameSpec kFtRawLoSpec{0xC, "FtRawLo", "Raw strain channels 0-2 (TX mode raw or both).", "raw strain count, tare removed", 0.0, ""};
inline constexpr FrameSpec kFtRawHiSpec{0xD, "FtRawHi", "Raw strain channels 3-5 (TX mode raw or both).", "raw strain count, tare removed", 0.0, ""};
using FtForce = FtQ15FrameT<kFtForceSpec>;
using FtTorque = FtQ15FrameT<kFtTorqueSpec>;
using FtRawLo = FtQ15FrameT<kFtRawLoSpec>;
using FtRawHi = FtQ15FrameT<kFtRawHiSpec>;

// ---------------------------------------------------------------------------------------------------
// Class 4: skin boards -> host, ID[3:0] = triangle. Payload byte 0 = kind (bits 7:6) | seq (bits 5:0).
inline constexpr std::uint8_t kSkinKindLo = 0, kSkinKindHi = 1, kSkinKindAverage = 2, kSkinKindFd = 3;

struct SkinTaxelsLo {
  std::uint8_t triangle = 0;
  std::uint8_t seq = 0;
  std::array<std::uint8_t, 7> taxel{};
  static constexpr MessageInfo info{"SkinTaxelsLo",
                                    MsgClass::skin_periodic,
                                    kAnyLow,
                                    kSkinKindLo,
                                    2,
                                    6,
                                    8,
                                    false,
                                    Direction::to_host,
                                    "taxel mode, every period (50 Hz default)",
                                    "Taxels 0-6 of one triangle (0 = untouched ... 255)."};
  static constexpr auto schema() {
    return std::tuple{field(&SkinTaxelsLo::triangle, "triangle", kIdNibble, 4, 0, 15, "triangle on the board (ID[3:0])"),
                      field(&SkinTaxelsLo::seq, "seq", 0, 6, 0, 63,
                            "shared with SkinTaxelsHi; lock step: the SYNC cycle's low 6 bits, free-running: sample counter"),
                      field(&SkinTaxelsLo::taxel, "taxel", 8, 8, 0, 255, "taxels 0-6")};
  }
};
struct SkinTaxelsHi {
  std::uint8_t triangle = 0;
  std::uint8_t seq = 0;
  std::array<std::uint8_t, 5> taxel{};
  std::uint16_t out_of_range = 0;  // bit i: taxel i's raw count outside the front-end range
  std::uint8_t errors = 0;         // kSkinNotConnected | kSkinNoAck
  bool last = false;               // the sample's last triangle: the board's sample is complete
  static constexpr MessageInfo info{"SkinTaxelsHi",
                                    MsgClass::skin_periodic,
                                    kAnyLow,
                                    kSkinKindHi,
                                    2,
                                    6,
                                    8,
                                    false,
                                    Direction::to_host,
                                    "taxel mode, right after SkinTaxelsLo",
                                    "Taxels 7-11, out-of-range mask and error bits of one triangle."};
  static constexpr auto schema() {
    return std::tuple{field(&SkinTaxelsHi::triangle, "triangle", kIdNibble, 4, 0, 15, "triangle on the board (ID[3:0])"),
                      field(&SkinTaxelsHi::seq, "seq", 0, 6, 0, 63, "shared with SkinTaxelsLo"),
                      field(&SkinTaxelsHi::taxel, "taxel", 8, 8, 0, 255, "taxels 7-11"),
                      field(&SkinTaxelsHi::out_of_range, "out_of_range", 48, 12, 0, 4095, "bit i: taxel i out of range"),
                      field(&SkinTaxelsHi::errors, "errors", 60, 2, 0, 3, "bit 0 not connected, bit 1 no ack"),
                      field(&SkinTaxelsHi::last, "last", 62, 1, 0, 1, "the sample's last triangle (the sample is complete)")};
  }
};
struct SkinTriangleAverage {
  std::uint8_t triangle = 0;
  std::uint8_t seq = 0;
  std::uint8_t average = 0;
  bool out_of_range = false;
  std::uint8_t errors = 0;
  bool last = false;
  static constexpr MessageInfo info{"SkinTriangleAverage",
                                    MsgClass::skin_periodic,
                                    kAnyLow,
                                    kSkinKindAverage,
                                    2,
                                    6,
                                    3,
                                    false,
                                    Direction::to_host,
                                    "average mode, every period (~500 Hz default)",
                                    "Mean of a triangle's 12 taxels, for the fast mode."};
  static constexpr auto schema() {
    return std::tuple{field(&SkinTriangleAverage::triangle, "triangle", kIdNibble, 4, 0, 15, "triangle (ID[3:0])"),
                      field(&SkinTriangleAverage::seq, "seq", 0, 6, 0, 63, kSeqDoc),
                      field(&SkinTriangleAverage::average, "average", 8, 8, 0, 255, "mean taxel value"),
                      field(&SkinTriangleAverage::out_of_range, "out_of_range", 16, 1, 0, 1, "any taxel out of range"),
                      field(&SkinTriangleAverage::errors, "errors", 17, 2, 0, 3, "bit 0 not connected, bit 1 no ack"),
                      field(&SkinTriangleAverage::last, "last", 19, 1, 0, 1, "the sample's last triangle")};
  }
};
// CAN FD: up to 4 whole triangles per 64-byte frame; ID[3:0] = first triangle of the frame.
struct SkinFdTriangle {
  std::uint8_t triangle = 0;
  std::uint8_t errors = 0;
  std::array<std::uint8_t, kTaxelsPerTriangle> taxel{};
  std::uint16_t out_of_range = 0;
  static constexpr unsigned kBits = 120;  // 15 bytes
  static constexpr auto schema() {
    return std::tuple{field(&SkinFdTriangle::triangle, "triangle", 0, 4, 0, 15, "triangle on the board"),
                      field(&SkinFdTriangle::errors, "errors", 4, 2, 0, 3, "bit 0 not connected, bit 1 no ack"),
                      field(&SkinFdTriangle::taxel, "taxel", 8, 8, 0, 255, "taxels 0-11"),
                      field(&SkinFdTriangle::out_of_range, "out_of_range", 104, 12, 0, 4095, "bit i: taxel i out of range")};
  }
};
struct SkinTrianglesFd {
  std::uint8_t first = 0;
  std::uint8_t seq = 0;
  std::uint8_t count = 0;
  bool last = false;  // holds the sample's last triangle
  std::array<SkinFdTriangle, kFdTrianglesPerFrame> tri{};
  static constexpr MessageInfo info{"SkinTrianglesFd",
                                    MsgClass::skin_periodic,
                                    kAnyLow,
                                    kSkinKindFd,
                                    2,
                                    6,
                                    64,
                                    true,
                                    Direction::to_host,
                                    "taxel mode on CAN FD, every period",
                                    "Up to 4 whole triangles in one CAN FD frame; unused slots are zero."};
  static constexpr auto schema() {
    return std::tuple{field(&SkinTrianglesFd::first, "first", kIdNibble, 4, 0, 15, "first triangle (ID[3:0])"),
                      field(&SkinTrianglesFd::seq, "seq", 0, 6, 0, 63, kSeqDoc),
                      field(&SkinTrianglesFd::count, "count", 8, 3, 1, 4, "triangles in this frame"),
                      field(&SkinTrianglesFd::last, "last", 11, 1, 0, 1, "holds the sample's last triangle"),
                      field(&SkinTrianglesFd::tri, "tri", 16, 0, 0, 0, "triangle records, 15 bytes each")};
  }
  static constexpr bool validate(const SkinTrianglesFd& m) {
    for (std::size_t i = m.count; i < kFdTrianglesPerFrame; ++i) {
      const auto& t = m.tri[i];
      if (t.triangle || t.errors || t.out_of_range) return false;
      for (auto v : t.taxel)
        if (v) return false;
    }
    return true;
  }
};

}  // namespace skinwbc::proto

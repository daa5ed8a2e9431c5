// Every packet of the skinwbc CAN protocol. This file is the one definition: the codec, the DDS IDL
// (tools/protogen) and docs/protocol.md are generated from it.
#pragma once
#include <array>
#include <cstdint>
#include <tuple>

#include "skinwbc/proto/schema.hpp"

namespace skinwbc::proto {

inline constexpr std::uint8_t kProtocolVersion = 2;  // 2: lock-step samples name their SYNC; skin samples mark their last triangle
inline constexpr std::size_t kTaxelsPerTriangle = 12;
inline constexpr std::size_t kTrianglesPerBoard = 16;
inline constexpr std::size_t kJointsPerFrame = 3;  // joints per motor-board frame (and per board)
inline constexpr std::size_t kFtChannels = 6;
inline constexpr std::size_t kFdTrianglesPerFrame = 4;

enum class BoardType : std::uint8_t { unknown = 0, skin = 1, ft = 2, motor = 3 };
enum class BoardState : std::uint8_t { app = 0, bootloader = 1, safe = 2 };
// Skin boards: off, taxels (every taxel, ~50 Hz), average (one value per triangle, ~500 Hz).
// F/T boards: off (stop), calibrated, raw, both.
enum class TxMode : std::uint8_t { off = 0, taxels_or_calibrated = 1, average_or_raw = 2, both = 3 };
enum class BoardError : std::uint8_t {
  none = 0,
  unknown_command = 1,
  bad_argument = 2,
  not_supported = 3,
  nv_failure = 4,
  busy = 5,
  wrong_serial = 6,
};

// Skin taxel error bits.
inline constexpr std::uint8_t kSkinNotConnected = 1u << 0;
inline constexpr std::uint8_t kSkinNoAck = 1u << 1;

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

// ---------------------------------------------------------------------------------------------------
// Class 2: sensor-board management. Payload byte 0 = opcode; replies set bit 7 of the command's
// opcode; any command may instead be answered by ErrorReply.
#define SKINWBC_MGMT(Name, Op, Dir, Len, Doc) \
  static constexpr MessageInfo info { Name, MsgClass::board_mgmt, 0, Op, 8, 0, Len, false, Direction::Dir, "on request", Doc }

struct Ping {
  SKINWBC_MGMT("Ping", 0x01, to_board, 1, "Discover boards (send to 15 for all). Answered by PingReply.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct PingReply {
  BoardType board_type = BoardType::unknown;
  std::uint8_t protocol = kProtocolVersion;
  std::uint8_t fw_major = 0, fw_minor = 0, fw_patch = 0;
  BoardState state = BoardState::app;
  SKINWBC_MGMT("PingReply", 0x81, to_host, 7, "Board type, protocol and firmware version, state.");
  static constexpr auto schema() {
    return std::tuple{field(&PingReply::board_type, "board_type", 8, 8, 1, 3, "1 skin, 2 F/T, 3 motor"),
                      field(&PingReply::protocol, "protocol", 16, 8, 1, 255, "protocol version"),
                      field(&PingReply::fw_major, "fw_major", 24, 8, 0, 255, "firmware version"),
                      field(&PingReply::fw_minor, "fw_minor", 32, 8, 0, 255, ""),
                      field(&PingReply::fw_patch, "fw_patch", 40, 8, 0, 255, ""),
                      field(&PingReply::state, "state", 48, 8, 0, 2, "0 app, 1 bootloader, 2 safe")};
  }
};
struct GetSerial {
  SKINWBC_MGMT("GetSerial", 0x02, to_board, 1, "Ask for the serial number. Answered by SerialReply.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct SerialReply {
  std::uint32_t serial = 0;
  std::uint8_t hw_rev = 0;
  SKINWBC_MGMT("SerialReply", 0x82, to_host, 6, "Serial number and hardware revision.");
  static constexpr auto schema() {
    return std::tuple{field(&SerialReply::serial, "serial", 8, 32, 0, UINT32_MAX, "factory serial"),
                      field(&SerialReply::hw_rev, "hw_rev", 40, 8, 0, 255, "hardware revision")};
  }
};
struct SetAddress {
  std::uint8_t address = 0;
  std::uint32_t serial = 0;
  SKINWBC_MGMT("SetAddress", 0x03, to_board, 6, "Change the CAN address of the board with this serial (safe on a bus with clashing addresses).");
  static constexpr auto schema() {
    return std::tuple{field(&SetAddress::address, "address", 8, 8, 1, 14, "new address"),
                      field(&SetAddress::serial, "serial", 16, 32, 0, UINT32_MAX, "must match the board's serial")};
  }
};
struct AddressReply {
  std::uint8_t address = 0;
  SKINWBC_MGMT("AddressReply", 0x83, to_host, 2, "Address changed; sent from the new address.");
  static constexpr auto schema() { return std::tuple{field(&AddressReply::address, "address", 8, 8, 1, 14, "new address")}; }
};

struct TxModeFields {
  TxMode mode = TxMode::off;
  std::uint16_t period_us = 1000;
  static constexpr auto schema() {
    return std::tuple{field(&TxModeFields::mode, "mode", 8, 8, 0, 3, "skin: 0 off, 1 taxels, 2 average; F/T: 0 stop, 1 calibrated, 2 raw, 3 both"),
                      field(&TxModeFields::period_us, "period_us", 16, 16, 100, 65535, "TX period", 1e-6, "s")};
  }
};
struct SetTxMode : TxModeFields {
  SKINWBC_MGMT("SetTxMode", 0x04, to_board, 4, "Set what the board streams and how often. Answered by TxModeReply.");
};
struct GetTxMode {
  SKINWBC_MGMT("GetTxMode", 0x05, to_board, 1, "Ask for the TX mode. Answered by TxModeReply.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct TxModeReply : TxModeFields {
  SKINWBC_MGMT("TxModeReply", 0x84, to_host, 4, "Current TX mode and period.");
};

struct FtMatrixFields {
  std::uint8_t row = 0, col = 0;
  std::int16_t value = 0;
  static constexpr auto schema() {
    return std::tuple{field(&FtMatrixFields::row, "row", 8, 8, 0, 5, "output axis (Fx Fy Fz Tx Ty Tz)"),
                      field(&FtMatrixFields::col, "col", 16, 8, 0, 5, "strain channel"),
                      field(&FtMatrixFields::value, "value", 24, 16, INT16_MIN, INT16_MAX, "calibration entry, Q15", 1.0 / 32768)};
  }
};
struct FtSetMatrix : FtMatrixFields {
  SKINWBC_MGMT("FtSetMatrix", 0x10, to_board, 5, "Set one entry of the 6x6 calibration matrix. Answered by FtMatrixReply.");
};
struct FtMatrixReply : FtMatrixFields {
  SKINWBC_MGMT("FtMatrixReply", 0x90, to_host, 5, "One calibration matrix entry.");
};
struct FtGetMatrix {
  std::uint8_t row = 0, col = 0;
  SKINWBC_MGMT("FtGetMatrix", 0x11, to_board, 3, "Ask for one calibration matrix entry.");
  static constexpr auto schema() {
    return std::tuple{field(&FtGetMatrix::row, "row", 8, 8, 0, 5, "output axis"), field(&FtGetMatrix::col, "col", 16, 8, 0, 5, "strain channel")};
  }
};

struct FullScaleFields {
  std::uint8_t axis = 0;
  std::uint16_t full_scale = 0;
  static constexpr auto schema() {
    return std::tuple{field(&FullScaleFields::axis, "axis", 8, 8, 0, 5, "Fx Fy Fz Tx Ty Tz"),
                      field(&FullScaleFields::full_scale, "full_scale", 16, 16, 1, 65535, "N for forces, N·m for torques", 0.1, "N|N·m")};
  }
};
struct FtSetFullScale : FullScaleFields {
  SKINWBC_MGMT("FtSetFullScale", 0x12, to_board, 4, "Set the full scale of one axis. Answered by FtFullScaleReply.");
};
struct FtFullScaleReply : FullScaleFields {
  SKINWBC_MGMT("FtFullScaleReply", 0x92, to_host, 4, "Full scale of one axis.");
};
struct FtGetFullScale {
  std::uint8_t axis = 0;
  SKINWBC_MGMT("FtGetFullScale", 0x13, to_board, 2, "Ask for the full scale of one axis.");
  static constexpr auto schema() { return std::tuple{field(&FtGetFullScale::axis, "axis", 8, 8, 0, 5, "Fx Fy Fz Tx Ty Tz")}; }
};
struct TareFields {
  std::uint8_t channel = 0;
  std::int16_t offset = 0;
  static constexpr auto schema() {
    return std::tuple{field(&TareFields::channel, "channel", 8, 8, 0, 5, "strain channel"),
                      field(&TareFields::offset, "offset", 16, 16, INT16_MIN, INT16_MAX, "raw counts subtracted before calibration")};
  }
};
struct FtSetTare : TareFields {
  SKINWBC_MGMT("FtSetTare", 0x14, to_board, 4, "Set one channel's tare. Answered by FtTareReply.");
};
struct FtTareReply : TareFields {
  SKINWBC_MGMT("FtTareReply", 0x94, to_host, 4, "One channel's tare.");
};
struct FtGetTare {
  std::uint8_t channel = 0;
  SKINWBC_MGMT("FtGetTare", 0x15, to_board, 2, "Ask for one channel's tare.");
  static constexpr auto schema() { return std::tuple{field(&FtGetTare::channel, "channel", 8, 8, 0, 5, "strain channel")}; }
};
struct FtTareNow {
  SKINWBC_MGMT("FtTareNow", 0x16, to_board, 1, "Zero the sensor: the tare becomes the current raw readings. Answered by Ack.");
  static constexpr auto schema() { return std::tuple{}; }
};

struct SkinBoardFields {
  std::uint16_t enable_mask = 0;
  std::uint8_t taxel_period_ms = 20;
  std::uint8_t average_period_100us = 20;
  static constexpr auto schema() {
    return std::tuple{field(&SkinBoardFields::enable_mask, "enable_mask", 8, 16, 0, 65535, "bit t: triangle t enabled"),
                      field(&SkinBoardFields::taxel_period_ms, "taxel_period_ms", 24, 8, 1, 255, "taxel mode period", 1e-3, "s"),
                      field(&SkinBoardFields::average_period_100us, "average_period_100us", 32, 8, 1, 255, "average mode period", 1e-4, "s")};
  }
};
struct SkinSetBoard : SkinBoardFields {
  SKINWBC_MGMT("SkinSetBoard", 0x20, to_board, 5, "Set the skin board config. Answered by SkinBoardReply.");
};
struct SkinBoardReply : SkinBoardFields {
  SKINWBC_MGMT("SkinBoardReply", 0xA0, to_host, 5, "Skin board config.");
};
struct SkinGetBoard {
  SKINWBC_MGMT("SkinGetBoard", 0x21, to_board, 1, "Ask for the skin board config.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct SkinTriangleFields {
  std::uint8_t triangle = 0;
  std::uint8_t shift = 2;
  std::uint8_t threshold = 0;
  std::uint16_t drift_gain = 0;
  static constexpr auto schema() {
    return std::tuple{field(&SkinTriangleFields::triangle, "triangle", 8, 8, 0, 15, "triangle"),
                      field(&SkinTriangleFields::shift, "shift", 16, 8, 0, 8, "output = (raw - baseline) >> shift"),
                      field(&SkinTriangleFields::threshold, "threshold", 24, 8, 0, 255, "noise threshold, output counts"),
                      field(&SkinTriangleFields::drift_gain, "drift_gain", 32, 16, 0, 65535, "baseline tracking gain per sample, Q16", 1.0 / 65536)};
  }
};
struct SkinSetTriangle : SkinTriangleFields {
  SKINWBC_MGMT("SkinSetTriangle", 0x22, to_board, 6, "Set one triangle's config. Answered by SkinTriangleReply.");
};
struct SkinTriangleReply : SkinTriangleFields {
  SKINWBC_MGMT("SkinTriangleReply", 0xA2, to_host, 6, "One triangle's config.");
};
struct SkinGetTriangle {
  std::uint8_t triangle = 0;
  SKINWBC_MGMT("SkinGetTriangle", 0x23, to_board, 2, "Ask for one triangle's config.");
  static constexpr auto schema() { return std::tuple{field(&SkinGetTriangle::triangle, "triangle", 8, 8, 0, 15, "triangle")}; }
};

struct SaveConfig {
  SKINWBC_MGMT("SaveConfig", 0x30, to_board, 1, "Write the running config to non-volatile storage. Answered by Ack.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct Ack {
  std::uint8_t opcode = 0;
  SKINWBC_MGMT("Ack", 0xB0, to_host, 2, "Command done (for commands without a data reply).");
  static constexpr auto schema() { return std::tuple{field(&Ack::opcode, "opcode", 8, 8, 1, 127, "the command's opcode")}; }
};
struct Heartbeat {
  BoardState state = BoardState::app;
  std::uint32_t uptime_ms = 0;
  std::uint8_t can_errors = 0;
  SKINWBC_MGMT("Heartbeat", 0xB1, to_host, 7, "Unsolicited, every 100 ms: the board is alive.");
  static constexpr auto schema() {
    return std::tuple{field(&Heartbeat::state, "state", 8, 8, 0, 2, "0 app, 1 bootloader, 2 safe"),
                      field(&Heartbeat::uptime_ms, "uptime_ms", 16, 32, 0, UINT32_MAX, "time since boot", 1e-3, "s"),
                      field(&Heartbeat::can_errors, "can_errors", 48, 8, 0, 255, "CAN error counter (saturating)")};
  }
};
struct ErrorReply {
  std::uint8_t opcode = 0;
  BoardError code = BoardError::none;
  SKINWBC_MGMT("ErrorReply", 0xFF, to_host, 3, "The command failed.");
  static constexpr auto schema() {
    return std::tuple{
        field(&ErrorReply::opcode, "opcode", 8, 8, 0, 127, "the command's opcode"),
        field(&ErrorReply::code, "code", 16, 8, 1, 6, "1 unknown command, 2 bad argument, 3 not supported, 4 NV failure, 5 busy, 6 wrong serial")};
  }
};
#undef SKINWBC_MGMT

// ---------------------------------------------------------------------------------------------------
// Class 7: bootloader (flashing over CAN). Payload byte 0: opcode (< 0x40), data frame (0x40 | seq),
// or reply (0x80 | opcode). The data frame carries 7 bytes of image. The host sends up to
// kBootWindow data frames and a BootQuery; the board programs the window and answers with its next
// expected offset (go-back-N: frames after a gap are ignored).
#define SKINWBC_BOOT(Name, Op, Dir, Len, Doc) \
  static constexpr MessageInfo info { Name, MsgClass::bootloader, 0, Op, 8, 0, Len, false, Direction::Dir, "while flashing", Doc }

inline constexpr std::uint32_t kBootUnlock = 0xB007F1A5u;
inline constexpr std::uint8_t kBootWindow = 32;
inline constexpr std::uint8_t kBootDataBytes = 7;
enum class BootPhase : std::uint8_t { idle = 0, receiving = 1, verified = 2, failed = 3 };
enum class BootResult : std::uint8_t {
  ok = 0,
  bad_unlock = 1,
  too_large = 2,
  wrong_board = 3,
  bad_header = 4,
  crc_mismatch = 5,
  not_verified = 6,
  flash_error = 7,
  sequence = 8,
  truncated = 9,
  hw_incompatible = 10,
};

struct BootEnter {
  std::uint32_t unlock = 0;
  SKINWBC_BOOT("BootEnter", 0x01, to_board, 5, "Running app: reboot into the bootloader and stay. Needs kBootUnlock.");
  static constexpr auto schema() { return std::tuple{field(&BootEnter::unlock, "unlock", 8, 32, 0, UINT32_MAX, "0xB007F1A5")}; }
};
struct BootGetState {
  SKINWBC_BOOT("BootGetState", 0x02, to_board, 1, "Ask for the bootloader state. Answered by BootState.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootState {
  BoardState mode = BoardState::bootloader;
  BootPhase phase = BootPhase::idle;
  std::uint8_t active_slot = 0;
  std::uint8_t valid_slots = 0;                                          // bit s: slot s holds a valid image
  std::uint8_t version_major = 0, version_minor = 0, version_patch = 0;  // of the active image
  SKINWBC_BOOT("BootState", 0x82, to_host, 8, "Bootloader or app state, active slot and its version. Sent at boot too.");
  static constexpr auto schema() {
    return std::tuple{field(&BootState::mode, "mode", 8, 8, 0, 2, "0 app, 1 bootloader"),
                      field(&BootState::phase, "phase", 16, 8, 0, 3, "0 idle, 1 receiving, 2 verified, 3 failed"),
                      field(&BootState::active_slot, "active_slot", 24, 8, 0, 1, "A = 0, B = 1"),
                      field(&BootState::valid_slots, "valid_slots", 32, 8, 0, 3, "bit s: slot s valid"),
                      field(&BootState::version_major, "version_major", 40, 8, 0, 255, "active image version"),
                      field(&BootState::version_minor, "version_minor", 48, 8, 0, 255, ""),
                      field(&BootState::version_patch, "version_patch", 56, 8, 0, 255, "")};
  }
};
struct BootBegin {
  std::uint32_t size = 0;  // image bytes, header included
  std::uint32_t crc = 0;   // CRC-32 of the whole image
  SKINWBC_BOOT("BootBegin", 0x03, to_board, 8, "Start writing an image into the inactive slot. Answered by BootAck (offset 0) or BootError.");
  static constexpr auto schema() {
    return std::tuple{field(&BootBegin::size, "size", 8, 24, 1, 0xFFFFFF, "image bytes"),
                      field(&BootBegin::crc, "crc", 32, 32, 0, UINT32_MAX, "CRC-32 of the image")};
  }
};
struct BootData {
  std::uint8_t seq = 0;
  std::array<std::uint8_t, kBootDataBytes> data{};
  static constexpr MessageInfo info{"BootData",
                                    MsgClass::bootloader,
                                    0,
                                    1,
                                    2,
                                    6,
                                    8,
                                    false,
                                    Direction::to_board,
                                    "while flashing",
                                    "7 image bytes at offset 7 x n; seq = n mod 64 (a resent window never passes for the next)."};
  static constexpr auto schema() {
    return std::tuple{field(&BootData::seq, "seq", 0, 6, 0, 63, "(offset / 7) mod 64"),
                      field(&BootData::data, "data", 8, 8, 0, 255, "image bytes (the last frame is zero-padded)")};
  }
};
struct BootQuery {
  SKINWBC_BOOT("BootQuery", 0x04, to_board, 1, "Closes a window (and resumes after loss): program it, answer with BootAck.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootAck {
  std::uint32_t next_offset = 0;
  std::uint8_t window = kBootWindow;
  SKINWBC_BOOT("BootAck", 0x84, to_host, 5, "Everything before next_offset is written; send the next window from there.");
  static constexpr auto schema() {
    return std::tuple{field(&BootAck::next_offset, "next_offset", 8, 24, 0, 0xFFFFFF, "bytes written"),
                      field(&BootAck::window, "window", 32, 8, 1, 63, "frames per window")};
  }
};
struct BootEnd {
  SKINWBC_BOOT("BootEnd", 0x05, to_board, 1, "All sent: verify what was written. Answered by BootVerified or BootError.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootVerified {
  std::uint32_t crc = 0;
  std::uint8_t slot = 0;
  SKINWBC_BOOT("BootVerified", 0x85, to_host, 6, "The board's CRC over the written slot matches.");
  static constexpr auto schema() {
    return std::tuple{field(&BootVerified::crc, "crc", 8, 32, 0, UINT32_MAX, "CRC-32 the board computed"),
                      field(&BootVerified::slot, "slot", 40, 8, 0, 1, "slot written")};
  }
};
struct BootCommit {
  SKINWBC_BOOT("BootCommit", 0x06, to_board, 1, "Make the verified slot the active one. Answered by BootState.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootRollback {
  SKINWBC_BOOT("BootRollback", 0x07, to_board, 1, "Make the other valid slot active again. Answered by BootState.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootReboot {
  SKINWBC_BOOT("BootReboot", 0x08, to_board, 1, "Boot the active image now.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootError {
  std::uint8_t opcode = 0;
  BootResult result = BootResult::ok;
  std::uint32_t detail = 0;
  SKINWBC_BOOT("BootError", 0xFF, to_host, 7, "A bootloader command failed; detail: offset, size or CRC as fits (too large: the slot's size).");
  static constexpr auto schema() {
    return std::tuple{field(&BootError::opcode, "opcode", 8, 8, 0, 63, "the command's opcode"),
                      field(&BootError::result, "result", 16, 8, 1, 10,
                            "1 bad unlock, 2 too large, 3 wrong board, 4 bad header, 5 CRC mismatch, 6 not verified, 7 flash error, "
                            "8 sequence, 9 truncated, 10 hardware incompatible"),
                      field(&BootError::detail, "detail", 24, 32, 0, UINT32_MAX, "offset, size or CRC")};
  }
};
#undef SKINWBC_BOOT

}  // namespace skinwbc::proto

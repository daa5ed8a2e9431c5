// Class 2: sensor-board management (discovery, addresses, TX modes, calibration, NV).
#pragma once

#include <array>
#include <cstdint>
#include <tuple>

#include "skinwbc/proto/message_constants.hpp"
#include "skinwbc/proto/schema.hpp"

namespace skinwbc::proto {

// ---------------------------------------------------------------------------------------------------
// Class 2: sensor-board management. Payload byte 0 = opcode; replies set bit 7 of the command's
// opcode; any command may instead be answered by ErrorReply.
#define SKINWBC_MGMT(Name, Op, Dir, Len, Doc) \
  static constexpr MessageInfo info { Name, MsgClass::board_mgmt, 0, Op, 8, 0, Len, false, Direction::Dir, "on request", Doc }

// A board parameter: its Set command and its Reply share the fields, and the reply's opcode is the
// command's with bit 7 set (the Get command, which names the entry, is the next opcode).
struct ParamSpec {
  const char* set_name;
  const char* reply_name;
  std::uint8_t set_op;
  std::uint8_t len;
  const char* set_doc;
  const char* reply_doc;
};
template <class Fields, const ParamSpec& S>
struct ParamSet : Fields {
  static constexpr MessageInfo info{S.set_name, MsgClass::board_mgmt, 0, S.set_op, 8, 0, S.len, false, Direction::to_board, "on request", S.set_doc};
};
template <class Fields, const ParamSpec& S>
struct ParamReply : Fields {
  static constexpr MessageInfo info{
      S.reply_name,       MsgClass::board_mgmt, 0,          static_cast<std::uint8_t>(S.set_op | 0x80u), 8, 0, S.len, false,
      Direction::to_host, "on request",         S.reply_doc};
};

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
inline constexpr ParamSpec kTxModeParam{.set_name = "SetTxMode",
                                        .reply_name = "TxModeReply",
                                        .set_op = 0x04,
                                        .len = 4,
                                        .set_doc = "Set what the board streams and how often. Answered by TxModeReply.",
                                        .reply_doc = "Current TX mode and period."};
using SetTxMode = ParamSet<TxModeFields, kTxModeParam>;
using TxModeReply = ParamReply<TxModeFields, kTxModeParam>;
struct GetTxMode {
  SKINWBC_MGMT("GetTxMode", 0x05, to_board, 1, "Ask for the TX mode. Answered by TxModeReply.");
  static constexpr auto schema() { return std::tuple{}; }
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
inline constexpr ParamSpec kFtMatrixParam{.set_name = "FtSetMatrix",
                                          .reply_name = "FtMatrixReply",
                                          .set_op = 0x10,
                                          .len = 5,
                                          .set_doc = "Set one entry of the 6x6 calibration matrix. Answered by FtMatrixReply.",
                                          .reply_doc = "One calibration matrix entry."};
using FtSetMatrix = ParamSet<FtMatrixFields, kFtMatrixParam>;
using FtMatrixReply = ParamReply<FtMatrixFields, kFtMatrixParam>;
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
inline constexpr ParamSpec kFullScaleParam{.set_name = "FtSetFullScale",
                                           .reply_name = "FtFullScaleReply",
                                           .set_op = 0x12,
                                           .len = 4,
                                           .set_doc = "Set the full scale of one axis. Answered by FtFullScaleReply.",
                                           .reply_doc = "Full scale of one axis."};
using FtSetFullScale = ParamSet<FullScaleFields, kFullScaleParam>;
using FtFullScaleReply = ParamReply<FullScaleFields, kFullScaleParam>;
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
inline constexpr ParamSpec kTareParam{.set_name = "FtSetTare",
                                      .reply_name = "FtTareReply",
                                      .set_op = 0x14,
                                      .len = 4,
                                      .set_doc = "Set one channel's tare. Answered by FtTareReply.",
                                      .reply_doc = "One channel's tare."};
using FtSetTare = ParamSet<TareFields, kTareParam>;
using FtTareReply = ParamReply<TareFields, kTareParam>;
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
inline constexpr ParamSpec kSkinBoardParam{.set_name = "SkinSetBoard",
                                           .reply_name = "SkinBoardReply",
                                           .set_op = 0x20,
                                           .len = 5,
                                           .set_doc = "Set the skin board config. Answered by SkinBoardReply.",
                                           .reply_doc = "Skin board config."};
using SkinSetBoard = ParamSet<SkinBoardFields, kSkinBoardParam>;
using SkinBoardReply = ParamReply<SkinBoardFields, kSkinBoardParam>;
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
inline constexpr ParamSpec kSkinTriangleParam{.set_name = "SkinSetTriangle",
                                              .reply_name = "SkinTriangleReply",
                                              .set_op = 0x22,
                                              .len = 6,
                                              .set_doc = "Set one triangle's config. Answered by SkinTriangleReply.",
                                              .reply_doc = "One triangle's config."};
using SkinSetTriangle = ParamSet<SkinTriangleFields, kSkinTriangleParam>;
using SkinTriangleReply = ParamReply<SkinTriangleFields, kSkinTriangleParam>;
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

}  // namespace skinwbc::proto

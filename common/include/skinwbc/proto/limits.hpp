// The bounds on contacts, in one place. The wire's bound (the DDS contact list) is the largest; the
// host's fixed-size buffers stay within it, so whatever the host finds fits on the wire.
#pragma once

namespace skinwbc::proto {

inline constexpr int kContactsOnWire = 32;      // ContactList's bounded sequence (topics.hpp)
inline constexpr int kSkinContacts = 16;        // contacts the skin yields in one cycle, all patches together (ch. 2)
inline constexpr int kContactsPerSubchain = 8;  // contacts one F/T sensor's wrench is split among (§3.2.1)
inline constexpr int kSupportContacts = 8;      // the floating base's supports and force-controlled contacts (6.29)

static_assert(kSkinContacts <= kContactsOnWire && kContactsPerSubchain <= kSkinContacts);
static_assert(kSupportContacts + kSkinContacts <= kContactsOnWire);

}  // namespace skinwbc::proto

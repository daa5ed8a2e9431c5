<?xml version="1.0" encoding="UTF-8"?>
<!-- skinwbc across computers: the controller on the robot's host, monitors and reference senders on
     the lab network, multicast discovery. It picks the fastest interface by itself; on a host with
     several, name the robot's network instead: <NetworkInterface name="eth1"/> (see ip link).
     Use: export CYCLONEDDS_URI=file://$PWD/docs/dds/network.xml -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>

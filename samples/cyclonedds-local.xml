<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 configuration: loopback only, multicast off, unicast discovery on
     127.0.0.1. The programs use it unless CYCLONEDDS_URI is set; the tests always do.
     To reach a real ROS 2 cell, give your own file: CYCLONEDDS_URI=file:///path/cell.xml -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default"/>
    </Internal>
  </Domain>
</CycloneDDS>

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
      <!-- loopback MTU is 64 KiB: a 640x480 image in 5 datagrams instead of 230 -->
      <MaxMessageSize>65000B</MaxMessageSize>
      <FragmentSize>62000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <!-- as large as the kernel allows up to 4 MB (net.core.rmem_max), never an error -->
      <SocketReceiveBufferSize min="default" max="4MB"/>
    </Internal>
  </Domain>
</CycloneDDS>

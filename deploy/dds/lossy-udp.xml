<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS 2.9 profile for agents on separate hosts over a lossy network: UDPv4 only, as
     udp-only.xml, but a participant lease of 30 s announced every 500 ms instead of 5 s every
     second. A peer is dropped only when every announcement of a lease is lost: at 50 % loss
     that is 0.5^5 = 1 in 32 leases with udp-only.xml (peers are dropped and found again over
     and over), 0.5^60 here (never). The price: a peer that really dies (SIGKILL, a host that
     goes down) is noticed 30 s later, and until then the world's last wait for its readers to
     acknowledge the end of the run waits for it too (up to the agents' timeout). docs/protocol.md, "Lost
     peers". As in udp-only.xml, the shared-memory
     transport is switched off because on one machine it crosses network namespaces (they
     share /dev/shm), which would hide a broken network in the multi-host test. Discovery is
     the default multicast simple discovery (for large cells see discovery-server.xml). Socket
     buffers of 1 MiB (the kernel's default is 208 KiB): a burst from many agents at once, such as
     64 sensor agents answering one pose request, or 68 participants announcing themselves at
     start-up, overflowed the default. Select it with the agents' profile option: deploy/dds/lossy-udp.xml. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>argus_udp</transport_id>
      <type>UDPv4</type>
      <sendBufferSize>1048576</sendBufferSize>
      <receiveBufferSize>1048576</receiveBufferSize>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="argus">
    <rtps>
      <name>argus</name>
      <useBuiltinTransports>false</useBuiltinTransports>
      <userTransports>
        <transport_id>argus_udp</transport_id>
      </userTransports>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>30</sec></leaseDuration>
          <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>

<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS 2.9 profile for agents on separate hosts: UDPv4 only. The shared-memory
     transport is switched off because on one machine it crosses network namespaces (they
     share /dev/shm), which would hide a broken network in the multi-host test. Discovery is
     the default multicast simple discovery (for large cells see discovery-server.xml). Socket
     buffers of 1 MiB (the kernel's default is 208 KiB): a burst from many agents at once, such as
     64 sensor agents answering one pose request, or 68 participants announcing themselves at
     start-up, overflowed the default. Select it with the agents' profile option: deploy/dds/udp-only.xml. -->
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
          <leaseDuration><sec>5</sec></leaseDuration>
          <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>

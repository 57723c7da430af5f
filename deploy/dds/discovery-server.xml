<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS 2.9 profile for large cells (many sensor agents): UDPv4 only, and every agent a
     CLIENT of one Fast DDS discovery server instead of simple multicast discovery, in which
     each of n participants announces itself to and matches endpoints with each of the others
     (n = 68 processes for 64 sensors). A client sends its discovery data to the server alone
     and hears, through it, only of the participants whose topics match its own; it checks no
     other client's lease (the server does, and tells the clients who left).

     The server: GUID prefix 44.53.00.5f.45.50.52.4f.53.49.4d.41, the one that
     `fast-discovery-server -i 0` takes (Fast DDS's schema 44.53.<id in hex>.5f.45.50.52.4f.53.49.4d.41),
     listening on UDPv4 127.0.0.1:11811 (Fast DDS's default server port), that is on this host:

         fast-discovery-server -i 0 -l 127.0.0.1 -p 11811

     argus-launch, given its discovery-server flag and this profile, starts that very server
     itself (it reads the prefix, address and port below), waits until it listens, runs
     the agents, and stops it at the end. For agents on several hosts, copy this file, put the
     server host's address in <address> (and start the server with `-l` that address), and give
     the copy to every agent (deploy/multihost/README.md). Another concurrent cluster on the same
     host needs a copy with another port.

     Like udp-only.xml: no shared memory (agents may restart, docs/protocol.md), 5 s participant
     lease, and socket buffers of 1 MiB, so that a burst from many agents at once (64 sensor
     agents answering one pose request) does not overflow the kernel's 208 KiB default. -->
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
          <discoveryProtocol>CLIENT</discoveryProtocol>
          <discoveryServersList>
            <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
              <metatrafficUnicastLocatorList>
                <locator>
                  <udpv4>
                    <address>127.0.0.1</address>
                    <port>11811</port>
                  </udpv4>
                </locator>
              </metatrafficUnicastLocatorList>
            </RemoteServer>
          </discoveryServersList>
          <leaseDuration><sec>5</sec></leaseDuration>
          <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          <!-- How often a client that has not reached its server yet tries again (Fast DDS:
               450 ms); agents start beside the server, and 100 ms matched the 64-sensor cell
               about a second sooner. -->
          <clientAnnouncementPeriod><nanosec>100000000</nanosec></clientAnnouncementPeriod>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>

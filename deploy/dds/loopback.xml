<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS 2.9 profile for a cluster on one host: Fast DDS's builtin transports (shared
     memory and UDPv4), with liveliness and participant leases short enough that a dead agent
     is noticed in seconds rather than the default 20 s. Select it with
     the profile option, deploy/dds/loopback.xml (argus-launch passes it to every agent). -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="argus">
    <rtps>
      <name>argus</name>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>5</sec></leaseDuration>
          <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>

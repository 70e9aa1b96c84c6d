<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.glovearm</groupId>
    <artifactId>glovearm-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <artifactId>server</artifactId>
  <name>glovearm server</name>
  <description>The PC server: many clients, roles, routing, recording, the web app.</description>
  <properties>
    <glovearm.main.class>org.glovearm.server.cli.ServerMain</glovearm.main.class>
    <deb.name>glovearm-server</deb.name>
    <!-- The version the HiveMQ MQTT client is built on: one Netty in the jar set. -->
    <netty.version>4.1.140.Final</netty.version>
    <!-- The netty-tcnative release that Netty version is built against. -->
    <tcnative.version>2.0.85.Final</tcnative.version>
  </properties>
  <dependencies>
    <dependency><groupId>org.glovearm</groupId><artifactId>common-protocol</artifactId></dependency>
    <dependency><groupId>org.glovearm</groupId><artifactId>common-cli</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId></dependency>
    <dependency><groupId>info.picocli</groupId><artifactId>picocli</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-simple</artifactId><scope>runtime</scope></dependency>
    <!-- HdrHistogram: exact-enough percentiles at fixed memory per client for the status
         command's latency columns, and the benchmark's latency against intended send time;
         a hand-written histogram would be coarser and no smaller. No dependencies of its own. -->
    <dependency><groupId>org.hdrhistogram</groupId><artifactId>HdrHistogram</artifactId><version>2.2.2</version></dependency>
    <!-- HiveMQ MQTT client for the broker bridge: maintained (unlike Paho mqttv3, last released
         2020), asynchronous with automatic reconnect, and one Netty event loop shared by all
         clients, so the benchmark's load generator can hold a thousand subscribers in one JVM.
         Writing MQTT framing, keep-alive and reconnect by hand would be worse at all of it. -->
    <dependency><groupId>com.hivemq</groupId><artifactId>hivemq-mqtt-client</artifactId><version>1.4.2</version></dependency>
    <!-- Netty: every client connection (plain TCP, TLS, the web app's HTTP and WebSocket) on one
         small, fixed group of event-loop threads, one pipeline per transport, as Moquette does:
         SslHandler (the JDK's SSLEngine, driven through partial records, close_notify and buffer
         sizing, which a hand-driven SSLEngine on our own selector would have to get right anew),
         the HTTP codec and WebSocketServerProtocolHandler (RFC 6455 framing, masking, UTF-8 and
         size checks; the JDK has no WebSocket server). The HiveMQ client below is built on this
         same Netty 4.1, so it adds no second network stack; it replaced Jetty 12 and its thread
         pool for the web app. -->
    <dependency><groupId>io.netty</groupId><artifactId>netty-handler</artifactId><version>${netty.version}</version></dependency>
    <dependency><groupId>io.netty</groupId><artifactId>netty-codec-http</artifactId><version>${netty.version}</version></dependency>
    <!-- BoringSSL for that SslHandler (Netty's netty-tcnative, the native TLS that HiveMQ and
         Vert.x brokers run on): on JDK 17 a TLS 1.3 handshake with an EC P-256 key costs the
         server a few milliseconds of Java signing and key agreement and each record more than
         OpenSSL's, where Mosquitto is measured against (docs/benchmarks.md). Linux x86-64 and
         ARM64 builds; elsewhere the transport falls back to the JDK's provider (Tls.provider). -->
    <dependency><groupId>io.netty</groupId><artifactId>netty-tcnative-boringssl-static</artifactId><version>${tcnative.version}</version><classifier>linux-x86_64</classifier>
      <!-- It pulls in every platform's build; the package carries the two Linux ones only. -->
      <exclusions><exclusion><groupId>io.netty</groupId><artifactId>netty-tcnative-boringssl-static</artifactId></exclusion></exclusions></dependency>
    <dependency><groupId>io.netty</groupId><artifactId>netty-tcnative-boringssl-static</artifactId><version>${tcnative.version}</version><classifier>linux-aarch_64</classifier><exclusions><exclusion><groupId>io.netty</groupId><artifactId>netty-tcnative-boringssl-static</artifactId></exclusion></exclusions></dependency>
    <!-- The web app's real-browser test drives Debian's headless Chromium through its chromedriver,
         both named by path so that Selenium Manager never downloads anything. Test scope only. -->
    <dependency><groupId>org.seleniumhq.selenium</groupId><artifactId>selenium-chrome-driver</artifactId><version>4.53.0</version><scope>test</scope></dependency>
    <dependency><groupId>org.seleniumhq.selenium</groupId><artifactId>selenium-support</artifactId><version>4.53.0</version><scope>test</scope></dependency>
  </dependencies>
  <build>
    <plugins>
      <plugin>
        <!-- make mutation: the hub logic that runs without sockets (docs/testing.md). -->
        <groupId>org.pitest</groupId>
        <artifactId>pitest-maven</artifactId>
        <executions>
          <execution>
            <id>hub</id>
            <phase>none</phase>
            <configuration>
              <reportsDirectory>${project.build.directory}/pit-reports/hub</reportsDirectory>
              <targetClasses>
              <param>org.glovearm.server.hub.Outbox*</param>
              <param>org.glovearm.server.hub.StrikeBucket*</param>
              <param>org.glovearm.server.hub.Permissions*</param>
              <param>org.glovearm.server.hub.ClientProtocol*</param>
              <param>org.glovearm.server.recording.Replayer*</param>
              <param>org.glovearm.server.auth.Tokens</param>
              </targetClasses>
              <targetTests>
              <param>org.glovearm.server.hub.OutboxTest</param>
              <param>org.glovearm.server.hub.StrikeBucketTest</param>
              <param>org.glovearm.server.hub.PermissionsTest</param>
              <param>org.glovearm.server.hub.ClientProtocolTest</param>
              <param>org.glovearm.server.recording.ReplayerTest</param>
              <param>org.glovearm.server.auth.TokensTest</param>
              </targetTests>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-enforcer-plugin</artifactId>
        <executions>
          <execution>
            <id>no-sibling-in-main-scope</id>
            <goals><goal>enforce</goal></goals>
            <configuration>
              <rules>
                <!-- client, server and sim never depend on each other; tests may. -->
                <bannedDependencies>
                  <excludes>
                    <exclude>org.glovearm:client:*:*:compile</exclude>
                    <exclude>org.glovearm:client:*:*:runtime</exclude>
                    <exclude>org.glovearm:server:*:*:compile</exclude>
                    <exclude>org.glovearm:server:*:*:runtime</exclude>
                    <exclude>org.glovearm:sim:*:*:compile</exclude>
                    <exclude>org.glovearm:sim:*:*:runtime</exclude>
                  </excludes>
                </bannedDependencies>
              </rules>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin><groupId>org.apache.maven.plugins</groupId><artifactId>maven-jar-plugin</artifactId></plugin>
      <plugin><groupId>org.apache.maven.plugins</groupId><artifactId>maven-dependency-plugin</artifactId></plugin>
      <plugin>
        <!-- The Debian package (src/deb, README "Install"); after the two plugins above. -->
        <groupId>org.vafer</groupId>
        <artifactId>jdeb</artifactId>
        <configuration>
          <dataSet>
            <data>
              <src>${project.build.directory}/${project.build.finalName}.jar</src>
              <dst>/usr/share/glovearm-server/glovearm-server.jar</dst>
              <type>file</type>
              <mapper><type>perm</type><filemode>644</filemode></mapper>
            </data>
            <data>
              <src>${project.build.directory}/lib</src>
              <type>directory</type>
              <mapper><type>perm</type><prefix>/usr/share/glovearm-server/lib</prefix><filemode>644</filemode></mapper>
            </data>
            <data>
              <src>${project.basedir}/src/deb/glovearm-server</src>
              <type>file</type>
              <mapper><type>perm</type><prefix>/usr/bin</prefix><filemode>755</filemode></mapper>
            </data>
            <data>
              <src>${project.basedir}/src/deb/glovearm-server.service</src>
              <type>file</type>
              <mapper><type>perm</type><prefix>/lib/systemd/system</prefix><filemode>644</filemode></mapper>
            </data>
            <data>
              <src>${project.basedir}/src/deb/glovearm-server.default</src>
              <dst>/etc/default/glovearm-server</dst>
              <type>file</type>
              <conffile>true</conffile>
              <mapper><type>perm</type><filemode>644</filemode></mapper>
            </data>
            <data>
              <src>${project.basedir}/../README.md</src>
              <type>file</type>
              <mapper><type>perm</type><prefix>/usr/share/doc/glovearm-server</prefix><filemode>644</filemode></mapper>
            </data>
          </dataSet>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>

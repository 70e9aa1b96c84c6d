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
  <artifactId>client</artifactId>
  <name>glovearm client</name>
  <description>The Raspberry Pi client: capture, vision, fuzzy control, serial and server links.</description>
  <properties>
    <glovearm.main.class>org.glovearm.client.app.ClientMain</glovearm.main.class>
    <deb.name>glovearm-client</deb.name>
  </properties>
  <dependencies>
    <dependency><groupId>org.glovearm</groupId><artifactId>common-protocol</artifactId></dependency>
    <dependency><groupId>org.glovearm</groupId><artifactId>common-cli</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId></dependency>
    <dependency><groupId>info.picocli</groupId><artifactId>picocli</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-jdk14</artifactId><scope>runtime</scope></dependency>
    <dependency><groupId>org.opencv</groupId><artifactId>opencv</artifactId></dependency>
    <dependency><groupId>com.fazecast</groupId><artifactId>jSerialComm</artifactId></dependency>
    <!-- Test scope only: the end-to-end test runs the real server in-process and the
         simulated arm; main code never sees either. -->
    <dependency><groupId>org.glovearm</groupId><artifactId>sim</artifactId><scope>test</scope></dependency>
    <dependency><groupId>org.glovearm</groupId><artifactId>server</artifactId><scope>test</scope></dependency>
    <!-- JMH benchmarks live in src/test/java/org/glovearm/client/bench and run through
         scripts/benchmark.sh, never inside the unit tests. -->
    <dependency><groupId>org.openjdk.jmh</groupId><artifactId>jmh-core</artifactId><scope>test</scope></dependency>
    <dependency><groupId>org.openjdk.jmh</groupId><artifactId>jmh-generator-annprocess</artifactId><scope>test</scope></dependency>
  </dependencies>
  <build>
    <plugins>
      <plugin>
        <!-- make mutation: control and fuzzy logic; the vision stages, which need images, not a camera (docs/testing.md). -->
        <groupId>org.pitest</groupId>
        <artifactId>pitest-maven</artifactId>
        <executions>
          <execution>
            <id>control</id>
            <phase>none</phase>
            <configuration>
              <reportsDirectory>${project.build.directory}/pit-reports/control</reportsDirectory>
              <targetClasses>
              <param>org.glovearm.client.control.*</param>
              </targetClasses>
              <targetTests>
              <param>org.glovearm.client.control.*</param>
              </targetTests>
            </configuration>
          </execution>
          <execution>
            <id>vision</id>
            <phase>none</phase>
            <configuration>
              <reportsDirectory>${project.build.directory}/pit-reports/vision</reportsDirectory>
              <targetClasses>
              <param>org.glovearm.client.vision.*</param>
              </targetClasses>
              <targetTests>
              <param>org.glovearm.client.vision.*</param>
              </targetTests>
              <!-- Whole-video accuracy and the native-memory soak take minutes per run and
                   test the same stages the unit tests cover; the OpenCV loader is not logic. -->
              <excludedTestClasses>
                <param>org.glovearm.client.vision.VideoAccuracyTest</param>
                <param>org.glovearm.client.vision.NativeMemorySoakTest</param>
              </excludedTestClasses>
              <excludedClasses><param>org.glovearm.client.vision.OpenCv</param></excludedClasses>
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
        <!-- The man pages, bash completion and changelog the package carries (parent pom). -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-antrun-plugin</artifactId>
      </plugin>
      <plugin>
        <!-- The Debian package (src/deb, README "Install"); after the two plugins above. -->
        <groupId>org.vafer</groupId>
        <artifactId>jdeb</artifactId>
        <configuration>
          <dataSet>
            <data>
              <src>${project.build.directory}/${project.build.finalName}.jar</src>
              <dst>/usr/share/glovearm-client/glovearm-client.jar</dst>
              <type>file</type>
              <mapper><type>perm</type><filemode>644</filemode></mapper>
            </data>
            <data>
              <!-- Every runtime jar but OpenCV's, which comes from Debian's libopencv-java. -->
              <src>${project.build.directory}/lib</src>
              <type>directory</type>
              <excludes>opencv-*.jar</excludes>
              <mapper><type>perm</type><prefix>/usr/share/glovearm-client/lib</prefix><filemode>644</filemode></mapper>
            </data>
            <data>
              <!-- The manifest asks for lib/opencv-4.6.0.jar: point it at Debian's jar, which
                   matches the JNI library in /usr/lib/jni on every architecture. -->
              <type>link</type>
              <symlink>true</symlink>
              <linkName>/usr/share/glovearm-client/lib/opencv-${opencv.version}.jar</linkName>
              <linkTarget>../../java/opencv.jar</linkTarget> <!-- relative within /usr (policy 10.5) -->
            </data>
            <data>
              <src>${project.basedir}/src/deb/glovearm-client</src>
              <type>file</type>
              <mapper><type>perm</type><prefix>/usr/bin</prefix><filemode>755</filemode></mapper>
            </data>
            <data>
              <src>${project.basedir}/src/deb/glovearm-client.service</src>
              <type>file</type>
              <mapper><type>perm</type><prefix>/lib/systemd/system</prefix><filemode>644</filemode></mapper>
            </data>
            <data>
              <src>${project.basedir}/src/deb/client.properties</src>
              <type>file</type>
              <conffile>true</conffile>
              <!-- It may hold the server token: root only until postinst gives it to the group glovearm. -->
              <mapper><type>perm</type><prefix>/etc/glovearm</prefix><filemode>640</filemode></mapper>
            </data>
            <data>
              <!-- Debian policy 12.5 and 12.7: the licence terms and the changelog; lintian (the
                   package tests) checks both. -->
              <src>${project.basedir}/src/deb/copyright</src>
              <type>file</type>
              <mapper><type>perm</type><prefix>/usr/share/doc/glovearm-client</prefix><filemode>644</filemode></mapper>
            </data>
            <data>
              <!-- The lintian warnings left, each with why (README.Debian says the same). -->
              <src>${project.basedir}/src/deb/lintian-overrides</src>
              <dst>/usr/share/lintian/overrides/glovearm-client</dst>
              <type>file</type>
              <mapper><type>perm</type><filemode>644</filemode></mapper>
            </data>
            <data>
              <src>${project.basedir}/src/deb/README.Debian</src>
              <type>file</type>
              <mapper><type>perm</type><prefix>/usr/share/doc/glovearm-client</prefix><filemode>644</filemode></mapper>
            </data>
            <data>
              <src>${project.build.directory}/deb-doc/changelog.gz</src>
              <type>file</type>
              <mapper><type>perm</type><prefix>/usr/share/doc/glovearm-client</prefix><filemode>644</filemode></mapper>
            </data>
            <data>
              <src>${project.build.directory}/deb-doc/man1</src>
              <type>directory</type>
              <mapper><type>perm</type><prefix>/usr/share/man/man1</prefix><filemode>644</filemode></mapper>
            </data>
            <data>
              <src>${project.build.directory}/deb-doc/glovearm-client</src>
              <type>file</type>
              <mapper><type>perm</type><prefix>/usr/share/bash-completion/completions</prefix><filemode>644</filemode></mapper>
            </data>
            <data>
              <src>${project.basedir}/../README.md</src>
              <type>file</type>
              <mapper><type>perm</type><prefix>/usr/share/doc/glovearm-client</prefix><filemode>644</filemode></mapper>
            </data>
          </dataSet>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-failsafe-plugin</artifactId>
        <configuration>
          <systemPropertyVariables>
            <!-- ServerPackageIT checks the server's package here too, so the package-inspection
                 helper exists once (the server module is built first in the reactor). -->
            <glovearm.server.deb>${project.basedir}/../server/target/glovearm-server_${deb.version}_all.deb</glovearm.server.deb>
          </systemPropertyVariables>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>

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
  <artifactId>packaging</artifactId>
  <packaging>jar</packaging>
  <name>glovearm packaging</name>
  <description>Debian packages of the client and the server, with their systemd units.</description>

  <properties>
    <!-- Debian orders 0.1.0~SNAPSHOT before 0.1.0, as a pre-release should be. -->
    <deb.version>0.1.0~SNAPSHOT</deb.version>
    <client.dir>${project.basedir}/../client/target</client.dir>
    <server.dir>${project.basedir}/../server/target</server.dir>
    <maven.deploy.skip>true</maven.deploy.skip>
  </properties>

  <!-- Only to build after client and server: the packages take their jars and lib/ folders as
       those modules' package phase lays them out (the manifests' class paths point there). -->
  <dependencies>
    <dependency><groupId>org.glovearm</groupId><artifactId>client</artifactId><version>${project.version}</version><scope>provided</scope></dependency>
    <dependency><groupId>org.glovearm</groupId><artifactId>server</artifactId><scope>provided</scope></dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <!-- jdeb builds .deb files in pure Java (no dpkg-buildpackage, no debian/ tree), from the
             control files and data listed here. -->
        <groupId>org.vafer</groupId>
        <artifactId>jdeb</artifactId>
        <version>1.15</version>
        <executions>
          <execution>
            <id>client-deb</id>
            <phase>package</phase>
            <goals><goal>jdeb</goal></goals>
            <configuration>
              <controlDir>${project.basedir}/client/control</controlDir>
              <deb>${project.build.directory}/glovearm-client_${deb.version}_all.deb</deb>
              <snapshotExpand>false</snapshotExpand>
              <dataSet>
                <data>
                  <src>${client.dir}/client-${project.version}.jar</src>
                  <dst>/usr/share/glovearm-client/glovearm-client.jar</dst>
                  <type>file</type>
                  <mapper><type>perm</type><filemode>644</filemode></mapper>
                </data>
                <data>
                  <!-- Every runtime jar but OpenCV's, which comes from Debian's libopencv-java. -->
                  <src>${client.dir}/lib</src>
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
                  <linkTarget>/usr/share/java/opencv.jar</linkTarget>
                </data>
                <data>
                  <src>${project.basedir}/client/glovearm-client</src>
                  <type>file</type>
                  <mapper><type>perm</type><prefix>/usr/bin</prefix><filemode>755</filemode></mapper>
                </data>
                <data>
                  <src>${project.basedir}/client/glovearm-client.service</src>
                  <type>file</type>
                  <mapper><type>perm</type><prefix>/lib/systemd/system</prefix><filemode>644</filemode></mapper>
                </data>
                <data>
                  <src>${project.basedir}/client/client.properties</src>
                  <type>file</type>
                  <conffile>true</conffile>
                  <mapper><type>perm</type><prefix>/etc/glovearm</prefix><filemode>644</filemode></mapper>
                </data>
                <data>
                  <src>${project.basedir}/../README.md</src>
                  <type>file</type>
                  <mapper><type>perm</type><prefix>/usr/share/doc/glovearm-client</prefix><filemode>644</filemode></mapper>
                </data>
              </dataSet>
            </configuration>
          </execution>
          <execution>
            <id>server-deb</id>
            <phase>package</phase>
            <goals><goal>jdeb</goal></goals>
            <configuration>
              <controlDir>${project.basedir}/server/control</controlDir>
              <deb>${project.build.directory}/glovearm-server_${deb.version}_all.deb</deb>
              <snapshotExpand>false</snapshotExpand>
              <dataSet>
                <data>
                  <src>${server.dir}/server-${project.version}.jar</src>
                  <dst>/usr/share/glovearm-server/glovearm-server.jar</dst>
                  <type>file</type>
                  <mapper><type>perm</type><filemode>644</filemode></mapper>
                </data>
                <data>
                  <src>${server.dir}/lib</src>
                  <type>directory</type>
                  <mapper><type>perm</type><prefix>/usr/share/glovearm-server/lib</prefix><filemode>644</filemode></mapper>
                </data>
                <data>
                  <src>${project.basedir}/server/glovearm-server</src>
                  <type>file</type>
                  <mapper><type>perm</type><prefix>/usr/bin</prefix><filemode>755</filemode></mapper>
                </data>
                <data>
                  <src>${project.basedir}/server/glovearm-server.service</src>
                  <type>file</type>
                  <mapper><type>perm</type><prefix>/lib/systemd/system</prefix><filemode>644</filemode></mapper>
                </data>
                <data>
                  <src>${project.basedir}/server/glovearm-server.default</src>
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
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- The packages exist only after `package`: they are inspected by an integration test. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-failsafe-plugin</artifactId>
        <version>3.5.2</version>
        <configuration>
          <systemPropertyVariables>
            <glovearm.packages.dir>${project.build.directory}</glovearm.packages.dir>
            <glovearm.deb.version>${deb.version}</glovearm.deb.version>
          </systemPropertyVariables>
        </configuration>
        <executions>
          <execution>
            <goals><goal>integration-test</goal><goal>verify</goal></goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>

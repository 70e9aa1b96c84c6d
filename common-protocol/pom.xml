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
  <artifactId>common-protocol</artifactId>
  <name>glovearm common-protocol</name>
  <description>The wire formats shared by client, server, firmware emulation and sim. JDK only.</description>
  <build>
    <plugins>
      <plugin>
        <!-- make mutation: every class of the wire formats (docs/testing.md). -->
        <groupId>org.pitest</groupId>
        <artifactId>pitest-maven</artifactId>
        <executions>
          <execution>
            <id>protocol</id>
            <phase>none</phase>
            <configuration>
              <reportsDirectory>${project.build.directory}/pit-reports/protocol</reportsDirectory>
              <targetClasses>
              <param>org.glovearm.protocol.*</param>
              </targetClasses>
              <targetTests>
              <param>org.glovearm.protocol.*</param>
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
            <id>jdk-only</id>
            <goals><goal>enforce</goal></goals>
            <configuration>
              <rules>
                <!-- The wire formats must stay free of libraries: only test scope is allowed. -->
                <bannedDependencies>
                  <excludes><exclude>*:*:*:*:compile</exclude><exclude>*:*:*:*:runtime</exclude></excludes>
                </bannedDependencies>
              </rules>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>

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
  <artifactId>sim</artifactId>
  <name>glovearm sim</name>
  <description>Simulated hardware: the glove video generator, a simulated arm behind a serial line, the firmware emulation harness.</description>
  <properties>
    <glovearm.main.class>org.glovearm.sim.arm.SimulatedArmMain</glovearm.main.class>
  </properties>
  <dependencies>
    <dependency><groupId>org.glovearm</groupId><artifactId>common-protocol</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId></dependency>
    <dependency><groupId>info.picocli</groupId><artifactId>picocli</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-jdk14</artifactId><scope>runtime</scope></dependency>
  </dependencies>
  <build>
    <plugins>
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
    </plugins>
  </build>
</project>

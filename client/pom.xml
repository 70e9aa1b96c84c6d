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
  </properties>
  <dependencies>
    <dependency><groupId>org.glovearm</groupId><artifactId>common-protocol</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId></dependency>
    <dependency><groupId>info.picocli</groupId><artifactId>picocli</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-simple</artifactId><scope>runtime</scope></dependency>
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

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
  <artifactId>common-cli</artifactId>
  <name>glovearm common-cli</name>
  <description>What the client's and the server's command lines share: a user's mistake as one plain line.
    Depends on picocli only, so common-protocol stays JDK-only and client and server never depend on each other.</description>
  <dependencies>
    <dependency><groupId>info.picocli</groupId><artifactId>picocli</artifactId></dependency>
  </dependencies>
  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-enforcer-plugin</artifactId>
        <executions>
          <execution>
            <id>picocli-only</id>
            <goals><goal>enforce</goal></goals>
            <configuration>
              <rules>
                <!-- A base for the programs, never a way round the module rule: no sibling module. -->
                <bannedDependencies>
                  <excludes><exclude>org.glovearm:*</exclude></excludes>
                </bannedDependencies>
              </rules>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>

<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>org.glovearm</groupId>
  <artifactId>glovearm-parent</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <packaging>pom</packaging>
  <name>glovearm</name>
  <description>Drive a robot arm with an IR-LED glove filmed by a cheap camera.</description>

  <!-- Dependency direction (checked by the enforcer below and by the module poms):
       common-protocol depends on the JDK alone; client, server and sim depend on it and
       never on each other in main scope. common-cli (picocli only) is what the client's and
       the server's command lines share. -->
  <modules>
    <module>common-protocol</module>
    <module>common-cli</module>
    <module>sim</module>
    <module>server</module>
    <module>client</module>
  </modules>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <project.reporting.outputEncoding>UTF-8</project.reporting.outputEncoding>

    <!-- OpenCV is Debian's libopencv-java 4.6.0 (also on Raspberry Pi OS, for ARM). Its jar is
         installed into the local Maven repository by `make deps` (scripts/setup.sh) from
         /usr/share/java/opencv-460.jar, so the build uses exactly the jar that matches the
         JNI library in /usr/lib/jni, never bundled x86 natives. -->
    <opencv.version>4.6.0</opencv.version>
    <opencv.jni.dir>/usr/lib/jni</opencv.jni.dir>
    <!-- Serial ports: the one maintained pure-Java library that opens ptys by path. -->
    <jserialcomm.version>2.11.4</jserialcomm.version>
    <junit.version>5.14.2</junit.version>
    <!-- SLF4J: one logging API for every module; in the runnable jars its java.util.logging binding,
         so that the JDK-only ConsoleLog (common-protocol) gives every program one console format
         (slf4j-simple's format is fixed: thread, level and class name on every line). -->
    <slf4j.version>2.0.17</slf4j.version>
    <!-- picocli: help, version, options and sub-commands without hand-written parsing. -->
    <picocli.version>4.7.7</picocli.version>
    <!-- JMH: the only sound way to measure per-frame costs of microseconds on the JVM. -->
    <jmh.version>1.37</jmh.version>
    <!-- Debian packages (client and server, each in its own src/deb): Debian orders
         0.1.0~SNAPSHOT before 0.1.0, as a pre-release should be. -->
    <deb.version>0.1.0~SNAPSHOT</deb.version>
  </properties>

  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.glovearm</groupId>
        <artifactId>common-protocol</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.glovearm</groupId>
        <artifactId>common-cli</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.glovearm</groupId>
        <artifactId>sim</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.glovearm</groupId>
        <artifactId>server</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.opencv</groupId>
        <artifactId>opencv</artifactId>
        <version>${opencv.version}</version>
      </dependency>
      <dependency>
        <groupId>com.fazecast</groupId>
        <artifactId>jSerialComm</artifactId>
        <version>${jserialcomm.version}</version>
      </dependency>
      <dependency>
        <groupId>org.slf4j</groupId>
        <artifactId>slf4j-api</artifactId>
        <version>${slf4j.version}</version>
      </dependency>
      <dependency>
        <groupId>org.slf4j</groupId>
        <artifactId>slf4j-jdk14</artifactId>
        <version>${slf4j.version}</version>
      </dependency>
      <dependency>
        <groupId>info.picocli</groupId>
        <artifactId>picocli</artifactId>
        <version>${picocli.version}</version>
      </dependency>
      <dependency>
        <groupId>org.openjdk.jmh</groupId>
        <artifactId>jmh-core</artifactId>
        <version>${jmh.version}</version>
      </dependency>
      <dependency>
        <groupId>org.openjdk.jmh</groupId>
        <artifactId>jmh-generator-annprocess</artifactId>
        <version>${jmh.version}</version>
      </dependency>
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>${junit.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <pluginManagement>
      <plugins>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-compiler-plugin</artifactId>
          <version>3.13.0</version>
          <configuration>
            <!-- Every lint but three: processing (JMH's annotation processor is not ours), serial
                 (no class is ever serialised) and try. try-with-resources here scopes the life of a
                 process or a guard (an emulated board, a throwaway root, a SIGTERM hook) whose
                 close() waits for it to end and so may throw InterruptedException, or that the
                 block never names: both are what javac's "try" lint reports (38 lines a build),
                 and both are meant. -->
            <compilerArgs>
              <arg>-Xlint:all,-processing,-serial,-try</arg>
            </compilerArgs>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-surefire-plugin</artifactId>
          <version>3.5.2</version>
          <configuration>
            <!-- The OpenCV JNI library lives outside the JDK's default path. -->
            <argLine>-Djava.library.path=${opencv.jni.dir} -Djava.util.logging.manager=org.glovearm.protocol.console.ConsoleLog$Manager -Djava.util.logging.config.class=org.glovearm.protocol.console.ConsoleLog$Tests -Dglovearm.log.program=${project.artifactId}</argLine>
            <trimStackTrace>false</trimStackTrace>
            <systemPropertyVariables>
              <glovearm.repo.root>${maven.multiModuleProjectDirectory}</glovearm.repo.root>
            </systemPropertyVariables>
            <environmentVariables>
              <!-- Not the installed /etc/glovearm/client.properties: tests must not drive a real arm. -->
              <GLOVEARM_SYSTEM_CONFIG>${project.build.directory}/no-system-config.properties</GLOVEARM_SYSTEM_CONFIG>
              <GLOVEARM_SERVER_CONFIG>${project.build.directory}/no-system-config.properties</GLOVEARM_SERVER_CONFIG>
              <!-- OpenCV's native warnings (videoio backends tried, absent cameras) as the launchers set it. -->
              <OPENCV_LOG_LEVEL>ERROR</OPENCV_LOG_LEVEL>
            </environmentVariables>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-jar-plugin</artifactId>
          <version>3.4.2</version>
          <configuration>
            <!-- Runnable jars (java -jar) that find their dependencies in lib/ beside them.
                 Not shaded: on the Pi the OpenCV jar must be the one matching Debian's JNI library. -->
            <archive>
              <manifest>
                <mainClass>${glovearm.main.class}</mainClass>
                <!-- Implementation-Version: what each program's version option prints, the pom's version. -->
                <addDefaultImplementationEntries>true</addDefaultImplementationEntries>
                <addClasspath>true</addClasspath>
                <classpathPrefix>lib/</classpathPrefix>
              </manifest>
            </archive>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-resources-plugin</artifactId>
          <version>3.3.1</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-install-plugin</artifactId>
          <version>3.1.3</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-dependency-plugin</artifactId>
          <version>3.8.1</version>
          <executions>
            <execution>
              <id>runtime-lib</id>
              <phase>package</phase>
              <goals><goal>copy-dependencies</goal></goals>
              <configuration>
                <outputDirectory>${project.build.directory}/lib</outputDirectory>
                <includeScope>runtime</includeScope>
              </configuration>
            </execution>
          </executions>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-shade-plugin</artifactId>
          <version>3.6.0</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-enforcer-plugin</artifactId>
          <version>3.5.0</version>
        </plugin>
        <plugin>
          <!-- A package's generated documents, in target/deb-doc, for jdeb (declared before it in a
               module, after the jar and dependency plugins): the man pages (picocli's
               ManPageGenerator writes AsciiDoc from the command's own options, asciidoctor turns
               it into troff), the bash completion (picocli's AutoComplete) and the changelog with
               the package's version; gzip -9n as Debian policy asks. -->
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-antrun-plugin</artifactId>
          <version>3.1.0</version>
          <dependencies>
            <dependency>
              <groupId>info.picocli</groupId>
              <artifactId>picocli-codegen</artifactId>
              <version>${picocli.version}</version>
            </dependency>
          </dependencies>
          <executions>
            <execution>
              <id>deb-doc</id>
              <phase>package</phase>
              <goals><goal>run</goal></goals>
              <configuration>
                <target>
                  <property name="doc" value="${project.build.directory}/deb-doc"/>
                  <delete dir="${doc}"/>
                  <mkdir dir="${doc}/adoc"/>
                  <mkdir dir="${doc}/man1"/>
                  <path id="program">
                    <pathelement location="${project.build.outputDirectory}"/>
                    <fileset dir="${project.build.directory}/lib" includes="*.jar"/>
                    <path refid="maven.plugin.classpath"/>
                  </path>
                  <java classname="picocli.codegen.docgen.manpage.ManPageGenerator" classpathref="program"
                        fork="true" failonerror="true">
                    <arg value="--outdir=${doc}/adoc"/>
                    <arg value="${glovearm.main.class}"/>
                  </java>
                  <apply executable="asciidoctor" parallel="true" failonerror="true">
                    <arg value="--backend=manpage"/>
                    <arg value="--destination-dir=${doc}/man1"/>
                    <arg value="--attribute=mansource=glovearm ${project.version}"/>
                    <arg value="--attribute=manmanual=glovearm"/>
                    <arg value="--attribute=reproducible"/>
                    <fileset dir="${doc}/adoc" includes="*.adoc"/>
                  </apply>
                  <apply executable="gzip" failonerror="true">
                    <arg value="-9nf"/>
                    <fileset dir="${doc}/man1" includes="*.1"/>
                  </apply>
                  <java classname="picocli.AutoComplete" classpathref="program" fork="true" failonerror="true">
                    <arg value="--name=${deb.name}"/>
                    <arg value="--completionScript=${doc}/${deb.name}"/>
                    <arg value="--force"/>
                    <arg value="${glovearm.main.class}"/>
                  </java>
                  <!-- Sourced by bash-completion, never run: no #! line (lintian). -->
                  <replaceregexp file="${doc}/${deb.name}" match="\A#![^\n]*\n" replace=""/>
                  <copy file="${project.basedir}/src/deb/changelog" tofile="${doc}/changelog">
                    <filterset><filter token="DEB_VERSION" value="${deb.version}"/></filterset>
                  </copy>
                  <exec executable="gzip" failonerror="true" output="${doc}/changelog.gz" logError="true">
                    <arg value="-9nc"/>
                    <arg value="${doc}/changelog"/>
                  </exec>
                </target>
              </configuration>
            </execution>
          </executions>
        </plugin>
        <plugin>
          <!-- jdeb builds .deb files in pure Java (no dpkg-buildpackage, no debian/ tree) from a
               module's src/deb/control and the data its pom lists. Declared after the jar and
               dependency plugins in a module, it runs after them in `package`, so the jar and
               lib/ it packs are in place. -->
          <groupId>org.vafer</groupId>
          <artifactId>jdeb</artifactId>
          <version>1.15</version>
          <configuration>
            <controlDir>${project.basedir}/src/deb/control</controlDir>
            <deb>${project.build.directory}/${deb.name}_${deb.version}_all.deb</deb>
            <snapshotExpand>false</snapshotExpand>
          </configuration>
          <executions>
            <execution>
              <id>deb</id>
              <phase>package</phase>
              <goals><goal>jdeb</goal></goals>
            </execution>
          </executions>
        </plugin>
        <plugin>
          <!-- PIT mutation testing (`make mutation`, docs/testing.md): it changes one operator at a
               time in the compiled classes and reruns the tests that cover it, showing where a
               real bug would pass every test; no coverage tool shows that. Never bound to a
               phase, so `make test` does not run it; each module names its own targets in
               executions invoked as pitest-maven:mutationCoverage@ID. -->
          <groupId>org.pitest</groupId>
          <artifactId>pitest-maven</artifactId>
          <version>1.30.2</version>
          <dependencies>
            <dependency>
              <groupId>org.pitest</groupId>
              <artifactId>pitest-junit5-plugin</artifactId>
              <version>1.2.3</version>
            </dependency>
          </dependencies>
          <configuration>
            <!-- The machine is shared; each target's run is meant to be run once, not fast. -->
            <threads>2</threads>
            <timestampedReports>false</timestampedReports>
            <outputFormats><format>HTML</format><format>XML</format><format>CSV</format></outputFormats>
            <!-- The same environment as surefire's above: OpenCV's JNI path, the repository
                 root, and no installed system config. -->
            <jvmArgs>
              <jvmArg>-Djava.library.path=${opencv.jni.dir}</jvmArg>
              <jvmArg>-Dglovearm.repo.root=${maven.multiModuleProjectDirectory}</jvmArg>
            </jvmArgs>
            <environmentVariables>
              <GLOVEARM_SYSTEM_CONFIG>${project.build.directory}/no-system-config.properties</GLOVEARM_SYSTEM_CONFIG>
              <GLOVEARM_SERVER_CONFIG>${project.build.directory}/no-system-config.properties</GLOVEARM_SERVER_CONFIG>
            </environmentVariables>
            <timeoutConstant>8000</timeoutConstant>
          </configuration>
        </plugin>
        <plugin>
          <!-- A module's *IT tests inspect what `package` made (its .deb), so they run after it. -->
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-failsafe-plugin</artifactId>
          <version>3.5.2</version>
          <configuration>
            <trimStackTrace>false</trimStackTrace>
            <systemPropertyVariables>
              <glovearm.deb>${project.build.directory}/${deb.name}_${deb.version}_all.deb</glovearm.deb>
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
    </pluginManagement>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-enforcer-plugin</artifactId>
        <executions>
          <execution>
            <id>enforce-platform</id>
            <goals><goal>enforce</goal></goals>
            <configuration>
              <rules>
                <requireJavaVersion><version>[17,)</version></requireJavaVersion>
                <requireMavenVersion><version>[3.8,)</version></requireMavenVersion>
              </rules>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>

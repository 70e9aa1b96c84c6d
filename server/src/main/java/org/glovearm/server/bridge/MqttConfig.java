// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.server.bridge;

import java.util.Objects;

/**
 * The broker the server bridges to (off unless configured). Topics, under {@code topicPrefix}:
 * {@code PREFIX/source/NAME} carries each source's {@code (x,y,z)} or {@code (x,y,z,w,g)} out;
 * a message on {@code PREFIX/arm/NAME/cmd} is sent to the connected arm NAME as if from a controller called
 * {@code mqtt}. Anyone who may publish there may move arms: guard it with the broker's ACLs.
 */
public record MqttConfig(String host, int port, String topicPrefix, String clientId) {
    public MqttConfig {
        Objects.requireNonNull(host, "host");
        if (port < 1 || port > 65535) {
            throw new IllegalArgumentException("broker port " + port + " outside 1..65535");
        }
        if (topicPrefix == null || topicPrefix.isEmpty() || topicPrefix.contains("+") || topicPrefix.contains("#")
                || topicPrefix.endsWith("/")) {
            throw new IllegalArgumentException("topic prefix must be a plain topic without wildcards or trailing '/'");
        }
        Objects.requireNonNull(clientId, "clientId");
    }

    public String sourceTopic(String source) {
        return topicPrefix + "/source/" + source;
    }

    public String armCommandFilter() {
        return topicPrefix + "/arm/+/cmd";
    }

    /** The arm named by a command topic, or null when the topic is not one. */
    public String armOf(String topic) {
        String head = topicPrefix + "/arm/";
        if (!topic.startsWith(head) || !topic.endsWith("/cmd")) {
            return null;
        }
        String arm = topic.substring(head.length(), topic.length() - "/cmd".length());
        return arm.contains("/") ? null : arm;
    }
}
